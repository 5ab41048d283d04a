"""``cbl robot info [--json]``: describe the simulated Dexter.

Lists the joints (name, limits, group), the actuated DOFs, the resources the language uses
(contacts, virtual contacts, gravity, cameras, head, joint groups) and the model frames. Needs
neither PyBullet nor Pinocchio: everything comes from the parameter table and the URDF builder.
"""

from __future__ import annotations

import argparse
import json
import sys
from cbl.robot import resources as res
from cbl.robot.coupling import actuated_dofs
from cbl.robot.urdf import build_model


def add_arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="robot_command", metavar="ACTION")
    info = sub.add_parser("info", help="joints, actuated DOFs, resources and frames")
    info.add_argument("--json", action="store_true", help="print JSON instead of text")


def describe() -> dict:
    """The robot description :func:`run` prints, as plain data."""
    model = build_model()
    joints = []
    for j in model.joints:
        if j.kind != "revolute":
            continue
        joints.append({"name": j.name, "lower_rad": j.limit.lower_rad,
                       "upper_rad": j.limit.upper_rad, "effort_nm": j.limit.effort_nm,
                       "group": res.group_of(j.name), "parent": j.parent, "child": j.child})
    return {
        "robot": "dexter",
        "joints": joints,
        "actuated_dofs": list(actuated_dofs()),
        "resources": {
            "contacts": {c: res.contact_frame(c) for c in res.CONTACTS},
            "virtual_contacts": {k: list(v) for k, v in res.VIRTUAL_CONTACTS.items()},
            "gravity": res.GRAVITY,
            "cameras": dict(res.CAMERAS),
            "head": {res.HEAD: list(res.HEAD_JOINTS)},
            "joint_groups": {k: list(v) for k, v in res.JOINT_GROUPS.items()},
            "actuated_groups": {k: list(v) for k, v in res.ACTUATED_GROUPS.items()},
        },
        "frames": [link.name for link in model.links],
    }


def _text(info: dict) -> str:
    out = [f"robot: {info['robot']}", f"joints ({len(info['joints'])}):"]
    for j in info["joints"]:
        out.append(f"  {j['name']:<18} [{j['lower_rad']:+.3f}, {j['upper_rad']:+.3f}] rad  "
                   f"{j['group']}")
    out.append(f"actuated DOFs ({len(info['actuated_dofs'])}): " + " ".join(info["actuated_dofs"]))
    r = info["resources"]
    out.append("contacts: " + ", ".join(f"{c} ({f})" for c, f in r["contacts"].items()))
    out.append("virtual contacts: " + ", ".join(f"{k}={{{','.join(v)}}}"
                                                for k, v in r["virtual_contacts"].items()))
    out.append(f"gravity: {r['gravity']}")
    out.append("cameras: " + ", ".join(f"{c} ({f})" for c, f in r["cameras"].items()))
    out.append("head: " + ", ".join(f"{k} ({', '.join(v)})" for k, v in r["head"].items()))
    out.append("joint groups:")
    for g, joints in r["joint_groups"].items():
        out.append(f"  {g}: {' '.join(joints)}")
    out.append(f"frames ({len(info['frames'])}): " + " ".join(info["frames"]))
    return "\n".join(out)


def run(args) -> int:
    if getattr(args, "robot_command", None) != "info":
        print("cbl robot: error: expected an action: info", file=sys.stderr)
        return 2
    info = describe()
    print(json.dumps(info, indent=2) if args.json else _text(info))
    return 0
