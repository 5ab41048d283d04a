"""Write ``scenes/beach_ball_held.json``: the beach ball resting on the open, palm-up left hand,
the right hand palm down 3 mm above it, the left fingertips 0.5 mm below it (the set-up of :mod:`cbl.bimanual.start`).

Run: ``.venv/bin/python experiments/bimanual/start.py`` (prints each palm's remaining IK error).
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np

from cbl.bimanual.start import PALM_DOWN, PALM_UP, HandPlacement, solve_hand
from cbl.experiments.start_pose import grasp_params
from cbl.fileio import write_atomic
from cbl.robot import names
from cbl.robot.kinematics import Kinematics
from cbl.robot.transforms import rot_z

ROOT = Path(__file__).resolve().parents[2]
CENTRE = (0.40, 0.0, 1.22)  # ball centre [m]: the left wrist 4.7 cm clear of the table and torso
# IK seeds of the arms (found by a search over palm yaws and random seeds for the largest
# clearance between the arms' links 3-7, the torso and the table): the elbows out to the sides.
SEEDS = {"left": (-1.135, 1.382, 0.218, 2.197, -1.052, 1.55, 0.194),
         "right": (-0.453, -1.408, 2.75, 1.646, -3.623, -1.471, 2.47)}
LEFT = HandPlacement("left", PALM_UP @ rot_z(math.pi / 4), 0.6, 0.45, 1.0, 0.0005)
RIGHT = HandPlacement("right", PALM_DOWN @ rot_z(math.pi / 4), 0.6, 0.45, 1.0, 0.003)


def main() -> int:
    params = grasp_params()
    kin = Kinematics(params)
    q = kin.q(params.ready_pose_rad)
    joints: dict[str, float] = {}
    for hand in (LEFT, RIGHT):
        for joint, v in zip(names.arm_joints(hand.side), SEEDS[hand.side]):
            q[kin.index(joint)] = v
        q, err = solve_hand(kin, params, q, hand, np.array(CENTRE), 0.18)
        print(f"{hand.side}: palm error {err:.2e} m + rad")
        if err > 1e-4:
            return 1
        joints.update({j: round(float(q[kin.index(j)]), 6) for j in names.arm_joints(hand.side)})
        joints.update({f"{hand.side}_spread": hand.spread_rad, f"{hand.side}_f1": hand.flexion_rad,
                       f"{hand.side}_f2": hand.flexion_rad, f"{hand.side}_f3": hand.f3_flexion_rad})
    scene = {
        "schema_version": 1,
        "description": "The 36 cm beach ball of thesis section 5.5 resting on the open, palm-up left hand, "
                       "the right hand palm down 3 mm above it: a guarded move of the right hand and the grasp "
                       "force controller reach the start state 10000001111. Written by experiments/bimanual/start.py.",
        "objects": [{"name": "beach_ball", "id": "ball", "position_m": list(CENTRE), "rpy_rad": [0, 0, 0]}],
        "robot": {"pose": "ready", "joints_rad": joints},
    }
    write_atomic(ROOT / "scenes" / "beach_ball_held.json", json.dumps(scene, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
