"""The vision sensor transforms of ``prelude.cbl`` over the simulated stereo head.

``StereoVision`` renders both cameras once per world state (time, joints and object poses),
segments each image against the empty-scene background of the current head pose, and answers
``sigma_cent2 sigma_maj2 sigma_min2`` per camera and ``sigma_cent3 sigma_maj3 sigma_min3
sigma_ecc sigma_phi sigma_len`` per camera pair. When a camera sees no blob every transform
that needs it raises :class:`~cbl.vision.errors.NoBlobError` naming that camera.

For a runtime: each method takes the resource names of the transform's arguments and returns a
numpy array (ImagePosition, ImageDisplacement [px]; Position, Displacement [m]) or a float
(Scalar). ``tau_p(head)`` is :meth:`StereoVision.tau_p_head`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cbl.vision.background import BackgroundCache
from cbl.vision.errors import NoBlobError
from cbl.vision.contour import contour_points
from cbl.vision.features import Features3, features3, features3_contour
from cbl.vision.head import head_axes, image_centre_px, image_jacobian
from cbl.vision.moments import AXIS_SCALE, Ellipse2, ellipse_of_mask
from cbl.vision.segment import DEFAULT_MIN_AREA_PX, DEFAULT_THRESHOLD, blob_mask
from cbl.vision.triangulate import PinholeCamera
from cbl.sim.camera import StereoHead


@dataclass(frozen=True)
class NoBlob:
    """A camera saw no foreground blob."""

    camera: str
    reason: str


@dataclass(frozen=True)
class CameraView:
    """One camera's image, its calibration and its blob (or why there is none)."""

    camera: PinholeCamera
    image: object  # cbl.sim.camera.CameraImage
    blob: Ellipse2 | NoBlob
    mask: np.ndarray | None


def measure_view(name: str, image, background, *, threshold: int = DEFAULT_THRESHOLD,
                 min_area_px: int = DEFAULT_MIN_AREA_PX,
                 axis_scale: float = AXIS_SCALE) -> CameraView:
    """Segment one image against its background and fit the blob ellipse (eq. 7.2)."""
    cam = PinholeCamera.of_image(name, image)
    mask = blob_mask(image.rgb, background.rgb, threshold=threshold, min_area_px=min_area_px)
    if mask is None:
        return CameraView(cam, image, NoBlob(name, "no foreground pixels"), None)
    if mask[0].any() or mask[-1].any() or mask[:, 0].any() or mask[:, -1].any():
        # A blob cut by the image border has a wrong centroid and axes: say so, do not guess.
        return CameraView(cam, image, NoBlob(name, "the blob touches the image border"), mask)
    return CameraView(cam, image, ellipse_of_mask(mask, axis_scale), mask)


def ellipse(view: CameraView) -> Ellipse2:
    """The view's blob ellipse, or NoBlobError naming the camera."""
    if isinstance(view.blob, NoBlob):
        raise NoBlobError(view.blob.camera, view.blob.reason)
    return view.blob


class StereoVision:
    """Vision sensors over a :class:`cbl.sim.world.World`.

    Args:
        world: the simulated world.
        head: a :class:`cbl.sim.camera.StereoHead` (made if not given).
        background: a :class:`BackgroundCache` (made if not given).
        axis_scale: half-axis per sqrt(eigenvalue), see :mod:`cbl.vision.moments`.
        method: how the 3-D axes are found: ``"contour"`` (default) triangulates the blob
            outline along epipolar lines (:mod:`cbl.vision.contour`); ``"axes"`` triangulates
            the image centroid and the ends c +- maj2, c +- min2 as eq. 7.2-7.4 write it.
    """

    METHODS = ("contour", "axes")

    def __init__(self, world, head=None, background: BackgroundCache | None = None, *,
                 axis_scale: float = AXIS_SCALE, method: str = "contour"):
        if method not in self.METHODS:
            raise ValueError(f"method must be one of {self.METHODS}, not {method!r}")
        self.method = method

        self.world = world
        self.head = head or StereoHead(world)
        self.background = background or BackgroundCache(self.head)
        self.axis_scale = axis_scale
        self._key = None
        self._views: dict[str, CameraView] = {}
        self._features: dict = {}

    def _state_key(self):
        w = self.world
        poses = tuple(np.concatenate(w.object_pose(i)).tobytes() for i in sorted(w.objects))
        return w.time_s, w.joint_state()[0].tobytes(), poses

    def views(self) -> dict[str, CameraView]:
        """Both cameras' views of the current world state (rendered once per state)."""
        key = self._state_key()
        if key != self._key:
            self._views = {
                cam: measure_view(cam, self.head.render(cam), self.background.image(cam),
                                  axis_scale=self.axis_scale)
                for cam in ("cam_l", "cam_r")}
            self._key = key
            self._features = {}
        return self._views

    # -- per image (eq. 7.2) ---------------------------------------------------------------
    def sigma_cent2(self, camera: str) -> np.ndarray:
        """Blob centroid in ``camera``'s image [px]."""
        return ellipse(self.views()[camera]).centroid_px

    def sigma_maj2(self, camera: str) -> np.ndarray:
        """Centroid to the end of the blob's major axis [px]."""
        return ellipse(self.views()[camera]).major_px

    def sigma_min2(self, camera: str) -> np.ndarray:
        """Centroid to the end of the blob's minor axis [px]."""
        return ellipse(self.views()[camera]).minor_px

    # -- stereo (eq. 7.2-7.7) --------------------------------------------------------------
    def features(self, left: str = "cam_l", right: str = "cam_r") -> Features3:
        """All 3-D features from the two cameras."""
        views = self.views()
        vl, vr = views[left], views[right]
        el, er = ellipse(vl), ellipse(vr)
        if self.method == "axes":
            return features3(vl.camera, el, vr.camera, er)
        if (key := (self._key, left, right)) not in self._features:
            points = contour_points(vl.camera, vl.mask, vr.camera, vr.mask)
            if len(points) < 6:
                raise NoBlobError(left, f"the blob's outline does not match {right}'s")
            axes = features3(vl.camera, el, vr.camera, er)
            eye = (vl.camera.centre_m + vr.camera.centre_m) / 2
            self._features[key] = features3_contour(points, axes.centroid_m - eye, axes.major_m, eye)
        return self._features[key]

    def sigma_cent3(self, left: str, right: str) -> np.ndarray:
        """Triangulated centroid in the base frame [m] (eq. 7.2)."""
        return self.features(left, right).centroid_m

    def sigma_maj3(self, left: str, right: str) -> np.ndarray:
        """Major half-axis in the base frame [m] (eq. 7.3)."""
        return self.features(left, right).major_m

    def sigma_min3(self, left: str, right: str) -> np.ndarray:
        """Minor half-axis in the base frame [m] (eq. 7.4)."""
        return self.features(left, right).minor_m

    def sigma_ecc(self, left: str, right: str) -> float:
        """Eccentricity |maj3| / |min3| (eq. 7.5)."""
        return self.features(left, right).eccentricity

    def sigma_phi(self, left: str, right: str) -> float:
        """Elevation of the major axis [rad] (eq. 7.6)."""
        return self.features(left, right).elevation_rad

    def sigma_len(self, left: str, right: str) -> float:
        """Length 2 |maj3| [m] (eq. 7.7)."""
        return self.features(left, right).length_m

    # -- the head (eq. 7.1) ----------------------------------------------------------------
    def sigma_p_head(self, camera: str = "cam_l") -> np.ndarray:
        """Where the head looks in ``camera``'s image: the principal point [px]."""
        return image_centre_px(self.views()[camera].camera)

    def tau_p_head(self, camera: str = "cam_l", depth_m: float | None = None) -> np.ndarray:
        """2 x 2 image Jacobian [px/rad] of the blob centroid over (pan, tilt) (eq. 7.1).

        The centroid's world point is taken on its viewing ray at ``depth_m`` along the optical
        axis, or at the triangulated centroid's depth if both cameras see the blob.
        """
        view = self.views()[camera]
        cam, uv = view.camera, ellipse(view).centroid_px
        if depth_m is None:
            x = cam.world_to_camera[:3, :3] @ self.sigma_cent3("cam_l", "cam_r") \
                + cam.world_to_camera[:3, 3]
            depth_m = float(x[2])
        ray = np.linalg.inv(cam.intrinsics) @ np.array([uv[0], uv[1], 1.0]) * depth_m
        r, t = cam.world_to_camera[:3, :3], cam.world_to_camera[:3, 3]
        point = r.T @ (ray - t)
        return image_jacobian(cam, point, head_axes(self.world))
