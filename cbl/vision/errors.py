"""Vision failures: no foreground blob in a camera, or a degenerate stereo geometry."""

from __future__ import annotations

from cbl.errors import CblError


class VisionError(CblError):
    """The vision layer could not produce a measurement."""


class NoBlobError(VisionError):
    """No foreground blob in a camera image: nothing downstream may run on a made-up position.

    Attributes:
        camera: the camera resource (``cam_l`` or ``cam_r``).
        reason: why, in the user's terms.
    """

    def __init__(self, camera: str, reason: str = "no foreground pixels"):
        self.camera = camera
        self.reason = reason
        super().__init__(f"no blob in {camera}: {reason}")
