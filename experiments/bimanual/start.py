"""Write ``scenes/beach_ball_held.json``: the beach ball resting on the open, palm-up left hand,
the right hand palm down 3 mm above it, the left fingertips 0.5 mm below it (the set-up of
:mod:`cbl.bimanual.start`), and ``scenes/beach_ball_side.json``: the right hand at the ball's
upper right instead.

Run: ``.venv/bin/python experiments/bimanual/start.py`` (prints each palm's remaining IK error).
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np

from cbl.bimanual.start import PALM_DOWN, PALM_UP, HandPlacement, facing_centre, solve_hand
from cbl.experiments.start_pose import grasp_params
from cbl.fileio import write_atomic
from cbl.robot import names
from cbl.robot.kinematics import Kinematics
from cbl.robot.transforms import rot_z

ROOT = Path(__file__).resolve().parents[2]
# Ball centre [m]. The rotation grasp carries each hand round the ball (section 4.4.2), so each arm
# must reach its own side and underneath the ball continuously, and the right hand its top (the
# held start). An IK survey over centres (x 0.30-0.65, z 0.95-1.40, y = 0; palm facing the centre
# every 15 degrees, warm-started along the arc) found: x <= 0.425 breaks the arcs at the elbow's
# limit (j4; at the former centre (0.40, 0, 1.22) the right hand stops at 50 degrees, the left at
# 310); the top is out of reach for z >= 1.30; z 1.20 leaves the lower hand 2 cm above the table.
CENTRE = (0.50, 0.0, 1.25)
# IK seeds of the arms (found by a search over palm yaws and random seeds for the largest
# clearance between the arms' links 3-7, the torso and the table): the elbows out to the sides.
SEEDS = {"left": (-1.135, 1.382, 0.218, 2.197, -1.052, 1.55, 0.194),
         "right": (-0.453, -1.408, 2.75, 1.646, -3.623, -1.471, 2.47)}
LEFT = HandPlacement("left", PALM_UP @ rot_z(math.pi / 4), 0.6, 0.45, 1.0, 0.0005)
RIGHT = HandPlacement("right", PALM_DOWN @ rot_z(math.pi / 4), 0.6, 0.45, 1.0, 0.003)


# The right hand beside the ball (90 degrees around it), touching it: Table 5.7's second state,
# where the right hand's rotation grasp starts. Seed from the survey's arc at this centre.
SIDE_RIGHT = HandPlacement("right", facing_centre(90.0, 3 * math.pi / 4), 0.6, 0.45, 1.0, 0.0)
SIDE_SEED = (2.5337, 0.6635, -0.8504, 2.7011, -0.5569, -0.6238, 0.117)


def write_scene(name: str, hands, description: str) -> bool:
    """Solve ``hands`` in turn and write ``scenes/NAME``; False if a palm is not reached."""
    params = grasp_params()
    kin = Kinematics(params)
    q = kin.q(params.ready_pose_rad)
    joints: dict[str, float] = {}
    for hand, seed in hands:
        for joint, v in zip(names.arm_joints(hand.side), seed):
            q[kin.index(joint)] = v
        q, err = solve_hand(kin, params, q, hand, np.array(CENTRE), 0.18)
        print(f"{name} {hand.side}: palm error {err:.2e} m + rad")
        if err > 1e-4:
            return False
        joints.update({j: round(float(q[kin.index(j)]), 6) for j in names.arm_joints(hand.side)})
        joints.update({f"{hand.side}_spread": hand.spread_rad, f"{hand.side}_f1": hand.flexion_rad,
                       f"{hand.side}_f2": hand.flexion_rad, f"{hand.side}_f3": hand.f3_flexion_rad})
    scene = {"schema_version": 1, "description": description + " Written by experiments/bimanual/start.py.",
             "objects": [{"name": "beach_ball", "id": "ball", "position_m": list(CENTRE), "rpy_rad": [0, 0, 0]}],
             "robot": {"pose": "ready", "joints_rad": joints}}
    write_atomic(ROOT / "scenes" / name, json.dumps(scene, indent=2) + "\n")
    return True


def main() -> int:
    held = write_scene("beach_ball_held.json", [(LEFT, SEEDS["left"]), (RIGHT, SEEDS["right"])],
                       "The 36 cm beach ball of thesis section 5.5 resting on the open, palm-up left hand, the right "
                       "hand palm down 3 mm above it: a guarded move of the right hand and the grasp force controller "
                       "reach the start state 10000001111.")
    side = write_scene("beach_ball_side.json", [(LEFT, SEEDS["left"]), (SIDE_RIGHT, SIDE_SEED)],
                       "The 36 cm beach ball of thesis section 5.5 resting on the open, palm-up left hand, the right "
                       "hand touching it beside it (90 degrees around it in the frontal plane): the start of the "
                       "rotation grasp of the right hand.")
    return 0 if held and side else 1


if __name__ == "__main__":
    sys.exit(main())
