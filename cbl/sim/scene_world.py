"""Build a simulated world from a validated scene, with an exact reset for repeated trials."""

from __future__ import annotations

from cbl.robot.coupling import actuated_dofs, full_from_actuated
from cbl.robot.params import RobotParams
from cbl.sim.servo import JointServo
from cbl.sim.world import World
from cbl.world.scene import Scene


class SceneWorld:
    """A :class:`World` with a :class:`JointServo`, set up as a scene describes.

    ``reset()`` returns to the state right after set-up, bit for bit (PyBullet saveState /
    restoreState plus the servo's targets and clutch states).

    Args:
        scene: a scene from :func:`cbl.world.scene.load_scene`.
        params: robot parameters (default Dexter).
        seed: seed for sensor noise.
        settle_s: time simulated after placing objects, so they rest before the snapshot.
        gui: show the simulation in the PyBullet GUI (needs a display).
    """

    def __init__(self, scene: Scene, params: RobotParams | None = None, *, seed: int = 0,
                 settle_s: float = 0.2, gui: bool = False):
        self.scene = scene
        self.world = World(params, seed=seed, gui=gui)
        start = dict(self.world.params.ready_pose_rad) if scene.robot.pose == "ready" else {}
        dofs = set(actuated_dofs())
        joints = {k: v for k, v in scene.robot.joints_rad.items() if k not in dofs}
        acted = {k: v for k, v in scene.robot.joints_rad.items() if k in dofs}
        start.update(joints)
        start.update(full_from_actuated(acted, params=self.world.params))
        if scene.robot.pose == "zero":
            self.world.set_joint_positions({n: 0.0 for n in self.world.movable_joints})
        self.world.set_joint_positions(start)
        for obj in scene.objects:
            self.world.add_object(obj.instance, obj.name, obj.position_m, obj.orientation_xyzw(),
                                  mass_kg=obj.mass_kg, friction=obj.friction)
        self.servo = JointServo(self.world)
        self.world.settle(settle_s)
        self.initial = self.world.snapshot()

    def reset(self) -> None:
        """Restore the state right after set-up exactly."""
        self.world.restore(self.initial)

    def close(self) -> None:
        """Disconnect the simulator."""
        self.world.close()
