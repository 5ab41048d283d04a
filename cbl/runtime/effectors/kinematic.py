"""Kinematic effectors: position and orientation Jacobians of the contacts (eq. 3.12), joint
selection (eq. 3.26), and the pan-tilt head's image Jacobian (eq. 7.1). Columns are the 26
actuated DOFs, J S with the finger coupling S (so a finger's one motor moves both its joints)."""

from __future__ import annotations

import numpy as np

from cbl.robot.resources import CAMERAS, HEAD_RESOURCES, contact_frame
from cbl.runtime.effectors.base import EachEffector, Effector
from cbl.runtime.implements import implements
from cbl.runtime.sensors.kinematic import check_head, dof_indices
from cbl.sim.camera import intrinsics


@implements("tau_p", "3.12")
class PositionJacobian(EachEffector):
    """tau_p(contact+): 3 x 26 linear Jacobian of each fingertip centre (eq. 3.12)."""

    kinds = frozenset({"contact"})

    def leaf(self, cycle, name):
        return cycle.jacobian(contact_frame(name))[:3]


@implements("tau_r")
class OrientationJacobian(EachEffector):
    """tau_r(contact+): 3 x 26 angular Jacobian of each fingertip frame."""

    kinds = frozenset({"contact"})

    def leaf(self, cycle, name):
        return cycle.jacobian(contact_frame(name))[3:]


@implements("tau_k", "3.26")
class JointSelection(Effector):
    """tau_k(joints+): rows select the groups' actuated DOFs (eq. 3.26)."""

    kinds = frozenset({"joints"})
    constant = True

    def jacobian(self, cycle, resources):
        """Made once per bound effector (``constant``); read-only, since it is shared."""
        idx = dof_indices(cycle.robot, resources)
        j = np.zeros((len(idx), cycle.robot.n))
        j[np.arange(len(idx)), idx] = 1.0
        j.setflags(write=False)
        return j


@implements("tau_p", "7.1")
class HeadImageJacobian(Effector):
    """tau_p(head): how the point a head resource looks at moves in its camera's image per
    radian of its joints [px/rad] (eq. 7.1): ``pan_tilt`` moves cam_l by pan and tilt,
    ``verge_l`` / ``verge_r`` one camera by its vergence (:data:`HEAD_RESOURCES`). Rotating the
    camera by w (camera axes) moves the gazed point to pixel offset f (w_y, -w_x) in the old
    image."""

    kinds = frozenset({"head"})

    def check(self, resources, context):
        check_head(resources)

    def jacobian(self, cycle, resources):
        hp = cycle.robot.params.head
        f = intrinsics(hp.width_px, hp.height_px, hp.vertical_fov_deg)[0, 0]
        blocks = []
        for r in resources:
            camera, joints = HEAD_RESOURCES[r.name]
            frame = CAMERAS[camera]
            rot = cycle.frame_rotation(frame)
            w_cam = rot.T @ cycle.jacobian(frame)[3:]
            j = np.zeros((2, cycle.robot.n))
            cols = [cycle.robot.dof_index[d] for d in joints]
            j[0, cols] = f * w_cam[1, cols]
            j[1, cols] = -f * w_cam[0, cols]
            blocks.append(j)
        return np.vstack(blocks)
