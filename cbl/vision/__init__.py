"""The vision layer of section 7.1.1: coarse visual features of one foreground object.

Pipeline, one module per stage in the order data flows:

- :mod:`~cbl.vision.background`: the empty-scene image per head pose (as on Dexter).
- :mod:`~cbl.vision.segment`: background subtraction and the largest connected blob.
- :mod:`~cbl.vision.moments`: blob centroid and half-axes from the covariance (eq. 7.2).
- :mod:`~cbl.vision.triangulate`: calibrated stereo triangulation, ``sigma_tri``.
- :mod:`~cbl.vision.features`: ``sigma_cent3``, ``sigma_maj3``, ``sigma_min3``, ``sigma_ecc``,
  ``sigma_phi``, ``sigma_len`` (eq. 7.2-7.7) in the robot base frame.
- :mod:`~cbl.vision.head`: the pan-tilt image Jacobian (eq. 7.1's effector transform) and a
  deterministic look-at by geometry.
- :mod:`~cbl.vision.sensors`: the sensor transforms of ``prelude.cbl`` over a simulated head.

The robot base frame is the URDF root link ``torso``: PyBullet loads it fixed at the world
origin (on the floor under the torso, x forward, y left, z up), so base and world coincide.
Nothing here reads the simulator's segmentation mask; tests use it as ground truth only.
"""

from cbl.vision.errors import NoBlobError, VisionError

__all__ = ["NoBlobError", "VisionError"]
