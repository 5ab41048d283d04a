"""Typed parameter table of the simulated Dexter, from which the URDF is generated.

Sources (see shared/DEXTER.md): WAM DH parameters, joint limits, masses, centres of mass,
inertias (libbarrett ``wam7w.conf``, "inertial specifications Sept 2008", expressed in DH frames)
and joint PD gains (libbarrett ``joint_position_control``); Barrett hand finger geometry and
limits (BH8-280 manual). Everything marked *plausible* below has no public source for Dexter and
was chosen to look and behave like the robot: the torso layout, the table, the stereo head
(baseline, offsets, field of view), hand and finger masses split between links, fingertip radius,
and the finger servo gains.

All lengths are in metres, angles in radians, masses in kilograms, inertias in kg m^2 about the
centre of mass, gains in N m/rad and N m s/rad.
"""

from __future__ import annotations

import math
from functools import lru_cache

from pydantic import BaseModel, ConfigDict, Field, model_validator

SCHEMA_VERSION = 1

Vec3 = tuple[float, float, float]


class _Model(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False)


class DHRow(_Model):
    """One row of a standard DH table, T = Rz(theta) Tz(d) Tx(a) Rx(alpha)."""

    a_m: float
    alpha_rad: float
    d_m: float


class Inertial(_Model):
    """Mass properties of one link: mass [kg], centre of mass [m], inertia about the COM [kg m^2].

    ``inertia`` is (ixx, ixy, ixz, iyy, iyz, izz) in the axes of the frame ``com_m`` is given in.
    """

    mass_kg: float = Field(gt=0)
    com_m: Vec3 = (0.0, 0.0, 0.0)
    inertia: tuple[float, float, float, float, float, float]


class JointLimit(_Model):
    """Position limits [rad], torque limit [N m] and velocity limit [rad/s] of one joint."""

    lower_rad: float
    upper_rad: float
    effort_nm: float = Field(gt=0)
    velocity_rad_s: float = Field(default=3.0, gt=0)

    @model_validator(mode="after")
    def _ordered(self) -> "JointLimit":
        if not self.lower_rad < self.upper_rad:
            raise ValueError("lower_rad must be below upper_rad")
        return self


class PDGains(_Model):
    """Joint PD gains: kp [N m/rad], kd [N m s/rad]."""

    kp: float = Field(ge=0)
    kd: float = Field(ge=0)


def _wam_dh() -> tuple[DHRow, ...]:
    half = math.pi / 2
    rows = ((0, -half, 0), (0, half, 0), (0.045, -half, 0.55), (-0.045, half, 0),
            (0, -half, 0.30), (0, half, 0), (0, 0, 0.0609))
    return tuple(DHRow(a_m=a, alpha_rad=al, d_m=d) for a, al, d in rows)


def _wam_inertials() -> tuple[Inertial, ...]:
    # libbarrett wam7w.conf, Sept 2008 specification; COM and inertia in DH frame i.
    data = (
        (10.7677, (-4.43e-3, 121.89e-3, -0.66e-3),
         (134880.33e-6, -2130.41e-6, -124.85e-6, 113283.69e-6, 685.55e-6, 90463.30e-6)),
        (3.8749, (-2.37e-3, 31.06e-3, 15.42e-3),
         (21409.58e-6, 271.72e-6, 24.61e-6, 13778.75e-6, -1819.20e-6, 15589.06e-6)),
        (1.8023, (-38.26e-3, 207.51e-3, 0.03e-3),
         (59110.77e-6, -2496.12e-6, 7.38e-6, 3245.50e-6, -17.67e-6, 59270.43e-6)),
        (2.17266212, (0.00553408, 0.00006822, 0.11927695),
         (0.01067491, 0.00004503, -0.00135557, 0.01058659, -0.00011002, 0.00282036)),
        (0.35655692, (0.00005483, 0.02886286, 0.00148493),
         (0.00037112, -0.00000008, -0.00000003, 0.00019434, -0.00001613, 0.00038209)),
        (0.40915886, (-0.00005923, -0.01686123, 0.02419052),
         (0.00054889, 0.00000019, -0.00000010, 0.00023846, -0.00004430, 0.00045133)),
        (0.07548270, (0.00014836, 0.00007252, -0.00335185),
         (0.00003911, 0.00000019, 0.0, 0.00003877, 0.0, 0.00007614)),
    )
    return tuple(Inertial(mass_kg=m, com_m=c, inertia=i) for m, c, i in data)


def _wam_limits() -> tuple[JointLimit, ...]:
    bounds = ((-2.6, 2.6), (-2.0, 2.0), (-2.8, 2.8), (-0.9, 3.1), (-4.76, 1.24), (-1.6, 1.6),
              (-3.0, 3.0))
    efforts = (25, 20, 15, 15, 5, 5, 5)
    return tuple(JointLimit(lower_rad=lo, upper_rad=hi, effort_nm=e)
                 for (lo, hi), e in zip(bounds, efforts))


def _wam_gains() -> tuple[PDGains, ...]:
    kp = (900, 2500, 600, 500, 50, 50, 8)
    kd = (10, 20, 5, 2, 0.5, 0.5, 0.05)
    return tuple(PDGains(kp=p, kd=d) for p, d in zip(kp, kd))


class WamParams(_Model):
    """One 7-DOF Barrett WAM (both of Dexter's arms share these numbers).

    Attributes:
        dh: DH table, joint 1 to 7; the row of joint 7 ends at the hand mount.
        base_to_shoulder_m: mounting plate to the J1/J2 intersection along J1.
        inertials: libbarrett link mass properties, in DH frame i (moved into URDF link frames
            by :mod:`cbl.robot.urdf`).
        limits: joint limits; efforts are libbarrett's control-signal limits.
        gains: libbarrett joint-position PD gains.
        home_rad: libbarrett's home pose (folded).
    """

    dh: tuple[DHRow, ...] = Field(default_factory=_wam_dh)
    base_to_shoulder_m: float = 0.346
    inertials: tuple[Inertial, ...] = Field(default_factory=_wam_inertials)
    limits: tuple[JointLimit, ...] = Field(default_factory=_wam_limits)
    gains: tuple[PDGains, ...] = Field(default_factory=_wam_gains)
    home_rad: tuple[float, ...] = (0.0, -2.0, 0.0, 3.13, 0.0, 0.0, 0.0)

    @model_validator(mode="after")
    def _seven(self) -> "WamParams":
        for name in ("dh", "inertials", "limits", "gains", "home_rad"):
            if len(getattr(self, name)) != 7:
                raise ValueError(f"wam.{name} must have 7 entries")
        return self


class HandParams(_Model):
    """Barrett hand (BH8-280 finger geometry) with Dexter's hemispherical load-cell fingertips.

    Palm frame: origin at the hand mount, z out of the palm, y towards F3. F3 is fixed at
    ``f3_offset_m`` along +y; F1 and F2 turn about spread axes at x = -/+ ``spread_axis_offset_m``
    and reach their flexion axes ``knuckle_to_flexion_m`` along -y at spread 0. At zero flexion
    the fingers lie nearly in the palm plane (``proximal_rest_rad``).

    Attributes:
        flexion_height_m: flexion axes above the hand mount.
        proximal_length_m: proximal flexion axis to distal flexion axis.
        distal_length_m: distal flexion axis to the fingertip surface along the distal link.
        distal_inner_offset_m: offset of the fingertip from the distal link axis towards the
            closing side (the manual's 9.5 mm; its direction is our reading).
        distal_bend_rad: fixed bend of the distal link towards the palm (about 42 deg).
        proximal_rest_rad: how far the proximal link leans outward from the palm normal at
            zero flexion. Barrett's finger DH puts the open proximal link 2.46 deg above the palm
            plane (fully open is flat; 140 deg of flexion closes it 52 deg past upright), which
            is what lets the fingertips open around a 10 cm towel roll (thesis 4.5.1): the
            default, 87.5 deg (the open fingertips span 28 cm and close around the roll at
            about 1 rad of flexion). 0 is the old upright-finger geometry (open fingertip
            centres only 3.2 cm apart).
        tip_radius_m: radius of the hemispherical cap (plausible; Dexter used ATI Nano17 cells,
            17 mm across).
        distal_per_proximal: coupling ratio before breakaway (distal = proximal / 3).
        breakaway_torque_nm: proximal torque at which the clutch lets go (plausible, GraspIt's
            Barrett model uses 0.5).
        finger_gains / spread_gains: PD gains of the finger joints (plausible, chosen stable at a
            1 ms step for these link inertias).
        clutch_hold_gains: PD gains holding a broken-away proximal joint where it stopped (the
            real worm drive cannot be back-driven), up to ``clutch_hold_effort_nm``.
    """

    f3_offset_m: float = 0.050
    spread_axis_offset_m: float = 0.025
    knuckle_to_flexion_m: float = 0.050
    flexion_height_m: float = 0.0754
    proximal_length_m: float = 0.070
    distal_length_m: float = 0.050
    distal_inner_offset_m: float = 0.0095
    distal_bend_rad: float = math.radians(42.0)
    proximal_rest_rad: float = math.radians(90.0 - 2.46)
    tip_radius_m: float = Field(default=0.010, gt=0)
    palm_radius_m: float = 0.045
    palm_mass_kg: float = 0.55
    knuckle_mass_kg: float = 0.02
    proximal_mass_kg: float = 0.10
    distal_mass_kg: float = 0.06
    tip_mass_kg: float = 0.02
    spread_limit: JointLimit = JointLimit(lower_rad=0.0, upper_rad=math.pi, effort_nm=2.0)
    proximal_limit: JointLimit = JointLimit(lower_rad=0.0, upper_rad=2.44, effort_nm=2.0)
    distal_limit: JointLimit = JointLimit(lower_rad=0.0, upper_rad=0.84, effort_nm=1.0)
    distal_per_proximal: float = 1.0 / 3.0
    breakaway_torque_nm: float = 0.5
    finger_gains: PDGains = PDGains(kp=10.0, kd=0.05)
    clutch_hold_gains: PDGains = PDGains(kp=40.0, kd=0.1)
    clutch_hold_effort_nm: float = 5.0
    spread_gains: PDGains = PDGains(kp=4.0, kd=0.03)
    tip_friction: float = 1.0


class HeadParams(_Model):
    """Stereo head (BiSight-like) on the torso: pan, tilt, one vergence joint per camera.

    No public numbers exist for Dexter's head; every value here is plausible, not measured.

    Attributes:
        pan_height_m: pan axis base above the torso top.
        tilt_height_m: tilt axis above the pan base.
        camera_forward_m: camera optical centres ahead of the tilt axis.
        baseline_m: distance between the two optical centres.
        vertical_fov_deg: vertical field of view of both cameras.
        width_px, height_px: default render resolution (the vision layer's).
        near_m, far_m: clipping planes of the renderer.
        default_tilt_rad: tilt of the start pose (positive looks down).
    """

    pan_height_m: float = 0.05
    tilt_height_m: float = 0.12
    camera_forward_m: float = 0.06
    baseline_m: float = 0.20
    vertical_fov_deg: float = 55.0
    width_px: int = 320
    height_px: int = 240
    near_m: float = 0.05
    far_m: float = 5.0
    pan_limit: JointLimit = JointLimit(lower_rad=-1.6, upper_rad=1.6, effort_nm=5.0)
    tilt_limit: JointLimit = JointLimit(lower_rad=-0.5, upper_rad=1.2, effort_nm=5.0)
    vergence_limit: JointLimit = JointLimit(lower_rad=-0.5, upper_rad=0.5, effort_nm=1.0)
    gains: PDGains = PDGains(kp=20.0, kd=0.5)
    vergence_gains: PDGains = PDGains(kp=2.0, kd=0.02)
    default_tilt_rad: float = 0.80
    mass_kg: float = 1.5
    camera_mass_kg: float = 0.2


class LayoutParams(_Model):
    """Where things are in the world (plausible, Dexter-like). World: x forward, y left, z up,
    origin on the floor under the torso.

    The WAM mounting plates sit on the torso sides at +-``arm_mount_y_m`` with J1 pointing
    sideways outwards and, at zero, the arm sticking straight out sideways; q2 = +pi/2 lets an
    arm hang down. The table top is ``table_top_z_m`` high, its near edge ``table_near_x_m``
    in front of the torso centre.
    """

    shoulder_height_m: float = 1.10
    arm_mount_x_m: float = 0.0
    arm_mount_y_m: float = 0.08
    arm_mount_yaw_rad: float = 0.5
    torso_size_m: Vec3 = (0.22, 0.20, 1.15)
    torso_mass_kg: float = 30.0
    table_top_z_m: float = 0.75
    table_near_x_m: float = 0.25
    table_size_m: Vec3 = (0.70, 1.20, 0.04)
    table_friction: float = 0.6
    reach_m: float = 1.05


def _ready_pose() -> dict[str, float]:
    # Both hands palm down about 0.23 m above the table, fingers open (found with Pinocchio
    # damped least squares, joints kept at least 0.2 rad inside their limits).
    right = (1.73, 1.07, -0.704, 2.876, 0.992, -1.28, 1.342)
    left = (-1.651, 1.021, 0.528, 2.875, -1.116, -1.381, 1.862)
    pose = {f"right_j{i + 1}": v for i, v in enumerate(right)}
    pose.update({f"left_j{i + 1}": v for i, v in enumerate(left)})
    pose["head_tilt"] = 0.80  # looking down at the table
    return pose


class RobotParams(_Model):
    """The whole parameter table of the simulated Dexter."""

    schema_version: int = SCHEMA_VERSION
    wam: WamParams = Field(default_factory=WamParams)
    hand: HandParams = Field(default_factory=HandParams)
    head: HeadParams = Field(default_factory=HeadParams)
    layout: LayoutParams = Field(default_factory=LayoutParams)
    ready_pose_rad: dict[str, float] = Field(default_factory=_ready_pose)


@lru_cache(maxsize=1)
def default_params() -> RobotParams:
    """The default Dexter parameter table (cached; the model is frozen)."""
    return RobotParams()
