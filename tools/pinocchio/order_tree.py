#!/usr/bin/env python3
"""Write robots/extra/order_tree.urdf: a branched tree whose joint order differs
between kinodyn's default (depth-first, children in <joint> document order) and
Pinocchio's (depth-first, children sorted by joint name, byte-wise).

    python3 tools/pinocchio/order_tree.py [-o robots/extra/order_tree.urdf]

Standard library only; the output is deterministic. What the names exercise:
upper case before lower case ("A_tool" < "a10"), digits compared as text
("a10" < "a9"), a fixed joint whose own name places the subtree below it
("m_mount" -> "y_wrist"), a non-ASCII name compared by its UTF-8 bytes
("\u03a9_spin" last), a mimic joint after its leader in Pinocchio's order but
before it in the document ("finger_2" follows "finger_1"), a prismatic and a
continuous joint, branches at the root and deeper.
"""

import argparse

# (link, mass, com xyz, ixx ixy ixz iyy iyz izz)
LINKS = [
    ("world", None, None, None),
    ("upper", 2.1, "0.02 -0.01 0.15", "0.031 0.001 -0.002 0.027 0.0015 0.012"),
    ("fore_b", 0.9, "0.1 0.0 0.02", "0.004 0 0.0005 0.011 0 0.010"),
    ("fore_a", 0.7, "0 0.05 0.03", "0.006 -0.0004 0 0.003 0.0002 0.005"),
    ("mount", 0.3, "0 0 0.01", "0.0003 0 0 0.0003 0 0.0004"),
    ("hand", 0.8, "0.01 0.02 0.04", "0.002 0.0001 0 0.0025 -0.0003 0.0018"),
    ("finger_a", 0.1, "0 0.01 0.03", "0.0002 0 0 0.0002 0.00001 0.00005"),
    ("finger_b", 0.12, "0 -0.01 0.03", "0.00025 0 0 0.00022 0 0.00006"),
    ("tip", 0.02, "0 0 0.005", "0.000002 0 0 0.000002 0 0.000001"),
    ("tool", 1.3, "-0.03 0 0.08", "0.014 0 0.001 0.016 0 0.006"),
    ("s10", 0.5, "0.04 0.01 0", "0.001 0.0002 0 0.003 0 0.0028"),
    ("s9", 0.6, "0 0.06 0.01", "0.0035 0 0 0.0011 0.0003 0.003"),
    ("spin", 0.4, "0.01 0 0.02", "0.0009 0 0 0.0009 0 0.0005"),
]

# (name, type, parent, child, origin xyz, origin rpy, axis, extra)
LIMIT = '<limit lower="-2.5" upper="2.5" effort="50" velocity="3"/>'
JOINTS = [
    ("\u03a9_spin", "revolute", "world", "spin", "0 -0.3 0.05", "0 0 0.4", "0 0 1", LIMIT),
    ("z_shoulder", "revolute", "world", "upper", "0 0 0.2", "0 0 0", "0 0 1", LIMIT),
    ("elbow_b", "revolute", "upper", "fore_b", "0 0.05 0.3", "0.3 0 0", "0 1 0", LIMIT),
    ("elbow_a", "prismatic", "upper", "fore_a", "0 -0.05 0.3", "0 0 0", "1 0 0",
     '<limit lower="-0.1" upper="0.2" effort="100" velocity="0.5"/>'),
    ("m_mount", "fixed", "world", "mount", "0.25 0 0.1", "0 0.2 0", None, ""),
    ("y_wrist", "continuous", "mount", "hand", "0 0 0.05", "0 0 0", "0 0 1", ""),
    ("finger_2", "revolute", "hand", "finger_b", "0 -0.02 0.08", "0 0 0", "1 0 0",
     LIMIT + '<mimic joint="finger_1" multiplier="-0.5" offset="0.1"/>'),
    ("finger_1", "revolute", "hand", "finger_a", "0 0.02 0.08", "0 0 0", "1 0 0", LIMIT),
    ("tip_joint", "fixed", "finger_b", "tip", "0 0 0.06", "0 0 0", None, ""),
    ("A_tool", "revolute", "world", "tool", "-0.25 0 0.1", "0 0 -0.7", "0 1 0", LIMIT),
    ("a10", "revolute", "world", "s10", "0 0.3 0.1", "0.2 0 0", "1 0 0", LIMIT),
    ("a9", "revolute", "world", "s9", "0 0.3 -0.1", "0 0 0", "0 0 1", LIMIT),
]


def urdf():
    out = ['<?xml version="1.0"?>',
           "<!-- Written by tools/pinocchio/order_tree.py: kinodyn's and Pinocchio's joint orders differ. -->",
           '<robot name="order_tree">']
    for name, mass, com, inertia in LINKS:
        if mass is None:
            out.append(f'  <link name="{name}"/>')
            continue
        ixx, ixy, ixz, iyy, iyz, izz = inertia.split()
        out += [f'  <link name="{name}">',
                "    <inertial>",
                f'      <origin xyz="{com}" rpy="0 0 0"/>',
                f'      <mass value="{mass}"/>',
                f'      <inertia ixx="{ixx}" ixy="{ixy}" ixz="{ixz}" iyy="{iyy}" iyz="{iyz}" izz="{izz}"/>',
                "    </inertial>",
                "  </link>"]
    for name, kind, parent, child, xyz, rpy, axis, extra in JOINTS:
        out.append(f'  <joint name="{name}" type="{kind}">')
        out.append(f'    <origin xyz="{xyz}" rpy="{rpy}"/>')
        out.append(f'    <parent link="{parent}"/>')
        out.append(f'    <child link="{child}"/>')
        if axis is not None:
            out.append(f'    <axis xyz="{axis}"/>')
        if extra:
            out.append(f"    {extra}")
        out.append("  </joint>")
    out.append("</robot>")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--out", default="robots/extra/order_tree.urdf")
    args = ap.parse_args()
    with open(args.out, "w", encoding="utf-8") as f:
        f.write(urdf())


if __name__ == "__main__":
    main()
