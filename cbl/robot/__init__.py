"""The simulated Dexter: parameter table, generated URDF, kinematics and resource names.

Nothing here imports PyBullet; :mod:`cbl.sim` runs the model, :mod:`cbl.robot.kinematics` loads
it into Pinocchio.
"""
