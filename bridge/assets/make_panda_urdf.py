#!/usr/bin/env python3
"""Writes bridge/assets/panda.urdf: the Panda's kinematic chain from Franka's published (modified,
Craig) DH parameters -- the same table as franka-facts/src/kinematics.rs -- with every link drawn
as primitives (a sphere at its joint, a cylinder to the next joint), so the robot description
needs no mesh files. Run from the repository root: python3 bridge/assets/make_panda_urdf.py"""
import math

# (a, d, alpha) for joints 1..7, then the flange (fixed)
DH = [(0.0, 0.333, 0.0), (0.0, 0.0, -math.pi / 2), (0.0, 0.316, math.pi / 2), (0.0825, 0.0, math.pi / 2),
      (-0.0825, 0.384, -math.pi / 2), (0.0, 0.0, math.pi / 2), (0.088, 0.0, math.pi / 2), (0.0, 0.107, 0.0)]
LIMITS = [(-2.8973, 2.8973), (-1.7628, 1.7628), (-2.8973, 2.8973), (-3.0718, -0.0698), (-2.8973, 2.8973),
          (-0.0175, 3.7525), (-2.8973, 2.8973)]
HAND_TCP = 0.1034


def origin(a, d, alpha):
    # Craig: RotX(alpha) TransX(a) RotZ(theta) TransZ(d) = Trans(a, -d sin(alpha), d cos(alpha)) RotX(alpha) RotZ(theta)
    return (a, -d * math.sin(alpha), d * math.cos(alpha)), (alpha, 0.0, 0.0)


def f(v):
    """Six decimals, no negative zero."""
    return f"{0.0 if abs(v) < 5e-7 else v:.6f}"


def cylinder_to(p, radius, color):
    """A cylinder from the link's origin to point p (in the link's frame)."""
    length = math.sqrt(sum(c * c for c in p))
    if length < 1e-6:
        return ""
    ux, uy, uz = (c / length for c in p)
    # rotate z onto u: pitch about y, then yaw about z
    pitch = math.acos(max(-1.0, min(1.0, uz)))
    yaw = math.atan2(uy, ux)
    mid = tuple(c / 2 for c in p)
    return (f'    <visual><origin xyz="{f(mid[0])} {f(mid[1])} {f(mid[2])}" rpy="0 {f(pitch)} {f(yaw)}"/>'
            f'<geometry><cylinder radius="{radius}" length="{f(length)}"/></geometry>'
            f'<material name="{color}"/></visual>\n')


def main():
    out = ['<?xml version="1.0"?>',
           '<!-- twinsync: the Franka Emika Panda drawn with primitives, joint origins from Franka\'s DH',
           '     parameters. Written by bridge/assets/make_panda_urdf.py; MIT OR Apache-2.0. -->',
           '<robot name="panda">',
           '  <material name="arm"><color rgba="0.92 0.92 0.95 1"/></material>',
           '  <material name="joint"><color rgba="0.25 0.25 0.3 1"/></material>']
    names = [f"panda_link{i}" for i in range(9)] + ["panda_hand_tcp"]
    # the next joint's origin in each link's frame
    nxt = [origin(*DH[i])[0] for i in range(8)] + [(0.0, 0.0, HAND_TCP), (0.0, 0.0, 0.0)]
    for i, name in enumerate(names):
        body = ""
        if i < 9:
            body += ('    <visual><geometry><sphere radius="0.065"/></geometry><material name="joint"/></visual>\n'
                     if i > 0 else
                     '    <visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.11" length="0.1"/></geometry>'
                     '<material name="joint"/></visual>\n')
            body += cylinder_to(nxt[i], 0.05, "arm")
        else:
            body += ('    <visual><origin xyz="0 0 -0.05"/><geometry><box size="0.2 0.05 0.06"/></geometry>'
                     '<material name="joint"/></visual>\n')
        out.append(f'  <link name="{name}">\n{body}  </link>')
    for i in range(7):
        (x, y, z), (r, p, yy) = origin(*DH[i])
        lo, hi = LIMITS[i]
        out.append(f'  <joint name="panda_joint{i + 1}" type="revolute"><parent link="{names[i]}"/>'
                   f'<child link="{names[i + 1]}"/><origin xyz="{f(x)} {f(y)} {f(z)}" rpy="{f(r)} {f(p)} {f(yy)}"/>'
                   f'<axis xyz="0 0 1"/><limit lower="{lo}" upper="{hi}" effort="87" velocity="2.175"/></joint>')
    (x, y, z), (r, p, yy) = origin(*DH[7])
    out.append(f'  <joint name="panda_joint8" type="fixed"><parent link="panda_link7"/><child link="panda_link8"/>'
               f'<origin xyz="{f(x)} {f(y)} {f(z)}" rpy="{f(r)} {f(p)} {f(yy)}"/></joint>')
    out.append(f'  <joint name="panda_hand_tcp_joint" type="fixed"><parent link="panda_link8"/>'
               f'<child link="panda_hand_tcp"/><origin xyz="0 0 {HAND_TCP}" rpy="0 0 {f(-math.pi / 4)}"/></joint>')
    out.append('</robot>')
    with open("bridge/assets/panda.urdf", "w") as out_file:
        out_file.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
