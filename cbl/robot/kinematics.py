"""Pinocchio model of Dexter, built from the generated URDF without mimic joints.

Every one of the 34 revolute joints is a free coordinate here; the finger coupling is applied on
top with :mod:`cbl.robot.coupling` (J_actuated = J_full S), so one model serves both coupling
regimes (before and after breakaway).

Configurations are numpy vectors in :attr:`Kinematics.joint_names` order, or dicts by joint name.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cbl.errors import RobotModelError
from cbl.robot.params import RobotParams
from cbl.robot.urdf import write_urdf


@dataclass(frozen=True)
class FramePose:
    """Pose of a frame in the world: rotation (3x3) and position [m]."""

    rotation: np.ndarray
    position: np.ndarray


class Kinematics:
    """Forward kinematics and frame Jacobians of Dexter (fixed base, world frame).

    Args:
        params: the parameter table (default Dexter); ignored when ``urdf_path`` is given.
        urdf_path: an already generated URDF.
    """

    def __init__(self, params: RobotParams | None = None, urdf_path: Path | None = None):
        import pinocchio as pin  # pinocchio is imported where kinematics is built: its import cost


        self._pin = pin
        path = Path(urdf_path) if urdf_path else write_urdf(params)
        try:
            self.model = pin.buildModelFromUrdf(str(path))
        except Exception as exc:  # pinocchio raises plain ValueError/RuntimeError
            raise RobotModelError(f"{path}: pinocchio could not load the model: {exc}") from exc
        self.data = self.model.createData()
        self.joint_names: tuple[str, ...] = tuple(self.model.names[i]
                                                  for i in range(1, self.model.njoints))
        self._index = {n: self.model.joints[self.model.getJointId(n)].idx_q
                       for n in self.joint_names}
        self.lower = np.array(self.model.lowerPositionLimit)
        self.upper = np.array(self.model.upperPositionLimit)

    @property
    def nq(self) -> int:
        """Number of joint coordinates (34)."""
        return self.model.nq

    def index(self, joint: str) -> int:
        """Position of ``joint`` in configuration vectors."""
        try:
            return self._index[joint]
        except KeyError:
            raise RobotModelError(f"no joint named {joint!r}") from None

    def q(self, values: Mapping[str, float] | None = None) -> np.ndarray:
        """A configuration vector: zeros, with ``values`` (by joint name) filled in."""
        q = np.zeros(self.nq)
        for name, value in (values or {}).items():
            q[self.index(name)] = value
        return q

    def has_frame(self, frame: str) -> bool:
        """Whether ``frame`` (a link or joint name) exists."""
        return self.model.existFrame(frame)

    def _frame_id(self, frame: str) -> int:
        if not self.model.existFrame(frame):
            raise RobotModelError(f"no frame named {frame!r}")
        return self.model.getFrameId(frame)

    def update(self, q: np.ndarray) -> None:
        """Run forward kinematics and frame placements for ``q``."""
        pin = self._pin
        pin.forwardKinematics(self.model, self.data, np.asarray(q, float))
        pin.updateFramePlacements(self.model, self.data)

    def frame_pose(self, q: np.ndarray, frame: str, update: bool = True) -> FramePose:
        """World pose of ``frame`` at ``q`` (``update=False`` reuses the last :meth:`update`)."""
        fid = self._frame_id(frame)
        if update:
            self.update(q)
        placement = self.data.oMf[fid]
        return FramePose(np.array(placement.rotation), np.array(placement.translation))

    def frame_jacobian(self, q: np.ndarray, frame: str) -> np.ndarray:
        """6 x nq Jacobian of ``frame``'s origin, LOCAL_WORLD_ALIGNED: rows (v [m/s], w [rad/s])
        in world axes per joint velocity [rad/s]."""
        pin = self._pin
        fid = self._frame_id(frame)
        q = np.asarray(q, float)
        pin.computeJointJacobians(self.model, self.data, q)
        pin.updateFramePlacements(self.model, self.data)
        return np.array(pin.getFrameJacobian(self.model, self.data, fid,
                                             pin.ReferenceFrame.LOCAL_WORLD_ALIGNED))

    def point_jacobian(self, q: np.ndarray, frame: str, offset_local: np.ndarray) -> np.ndarray:
        """3 x nq linear Jacobian of a point fixed in ``frame`` at ``offset_local`` [m] (frame
        axes), e.g. a contact point on a fingertip sphere."""
        j = self.frame_jacobian(q, frame)
        r_world = self.data.oMf[self._frame_id(frame)].rotation @ np.asarray(offset_local, float)
        # v_point = v_origin + w x r = v_origin - [r]x w
        skew = np.array([[0, -r_world[2], r_world[1]], [r_world[2], 0, -r_world[0]],
                         [-r_world[1], r_world[0], 0]])
        return j[:3] - skew @ j[3:]

    def gravity_torques(self, q: np.ndarray) -> np.ndarray:
        """Joint torques [N m] that hold the robot still against gravity at ``q``."""
        return np.array(self._pin.computeGeneralizedGravity(self.model, self.data,
                                                            np.asarray(q, float)))

    def mass_diagonal(self, q: np.ndarray, rows: np.ndarray | None = None) -> np.ndarray:
        """Diagonal of the joint-space mass matrix M(q) [kg m^2] (Pinocchio's CRBA), in
        Pinocchio's joint order, or only its entries at the indices ``rows``."""
        m = self._pin.crba(self.model, self.data, np.asarray(q, float))
        return np.diagonal(m).copy() if rows is None else m[rows, rows]
