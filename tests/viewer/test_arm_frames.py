#!/usr/bin/env python3
"""The replay draws each link's shapes in the link's CoM frame C, placed by the arm FMU's
link[k].p / link[k].quat outputs; lwr_replay.robot computes where the URDF link frame L sits in
C (X_CL) from the URDF on its own. This test runs the arm FMU on a motion of every joint and
checks, at every row, that those frames chain up as the URDF says:
  - link 1's frame L_1 is at the base's joint origin, rotated by q[1] about its axis;
  - L_{k+1} = L_k * (joint origin) * rotation(axis, q[k+1]), position and orientation;
  - the last link's L_7 is the flange (flange.p, flange.quat).
A wrong X_CL (for example the inertial origin applied the wrong way round) breaks all three.

usage: test_arm_frames.py --lwr-cosim EXE --fmu LwrArm.fmu --work DIR
"""

import argparse
import math
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "viewer"))

from lwr_replay.geometry import Pose, rotation_from_quaternion  # noqa: E402
from lwr_replay.result import read_result  # noqa: E402
from lwr_replay.robot import read_urdf  # noqa: E402

URDF = os.path.join(ROOT, "resources", "kuka_lwr4plus.urdf")
TOLERANCE = 1e-9  # [m] and [rad]: the CSV's numbers are exact, the FMU's kinematics ~1e-15


def axis_rotation(axis, angle):
    n = math.sqrt(sum(a * a for a in axis))
    x, y, z = (a / n for a in axis)
    c, s, C = math.cos(angle), math.sin(angle), 1 - math.cos(angle)
    return ((c + x * x * C, x * y * C - z * s, x * z * C + y * s),
            (y * x * C + z * s, c + y * y * C, y * z * C - x * s),
            (z * x * C - y * s, z * y * C + x * s, c + z * z * C))


def rotation_distance(A, B):
    """Angle [rad] of A^T B, from its sine and cosine (acos alone loses half the digits near 0)."""
    M = [[sum(A[k][i] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    sine = math.hypot(M[2][1] - M[1][2], M[0][2] - M[2][0], M[1][0] - M[0][1]) / 2
    return math.atan2(sine, (M[0][0] + M[1][1] + M[2][2] - 1) / 2)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--lwr-cosim", required=True)
    p.add_argument("--fmu", required=True)
    p.add_argument("--work", required=True)
    args = p.parse_args()
    os.makedirs(args.work, exist_ok=True)
    csv = os.path.join(args.work, "frames.csv")
    # Every joint away from zero and moving under gravity, so that no axis hides an error.
    starts = [0.4, 1.0, -0.7, 1.2, 0.9, -1.1, 0.6]
    rates = [0.5, 0.0, -0.8, 0.3, 1.0, 0.7, -1.5]
    # The reference description, which URDF below is (the FMU's default is the identified one,
    # whose centres of mass, and so its C frames, lie elsewhere).
    command = [args.lwr_cosim, "run-single", args.fmu, "--stop-time", "0.5", "--step-size", "0.01", "--output-file", csv,
               "--start-value", "robot_description", "kuka_lwr4plus.urdf"]
    for j, (q, qd) in enumerate(zip(starts, rates), start=1):
        command += ["--start-value", "q[%d]" % j, repr(q), "--start-value", "qd[%d]" % j, repr(qd)]
    subprocess.run(command, check=True)

    result = read_result(csv)
    robot = read_urdf(URDF)
    joints = {j.find("child").get("link"): j for j in ET.parse(URDF).getroot().findall("joint")}

    def origin(joint):
        o = joint.find("origin")
        return Pose.from_xyz_rpy([float(v) for v in o.get("xyz").split()], [float(v) for v in o.get("rpy").split()])

    def axis(joint):
        return [float(v) for v in joint.find("axis").get("xyz").split()]

    col = result.column
    worst_p, worst_r, checks = 0.0, 0.0, 0
    moved = max(abs(col("q[2]")[-1] - col("q[2]")[0]), abs(col("q[7]")[-1] - col("q[7]")[0]))
    if moved < 0.1:
        print("FAILED: the arm hardly moved (%.3g rad), the test would prove little" % moved)
        return 1
    # The frame joint 1 hangs from, in the world: the fixed joints from the root down to it.
    X_W_base = Pose()
    name = joints[robot.links[0].name].find("parent").get("link")
    while name in joints:
        X_W_base = origin(joints[name]) * X_W_base
        name = joints[name].find("parent").get("link")
    for row in range(len(result.time)):
        X_W_parent = X_W_base
        for k, link in enumerate(robot.links, start=1):
            p = [col("link[%d].p[%d]" % (k, i))[row] for i in (1, 2, 3)]
            q = [col("link[%d].quat[%d]" % (k, i))[row] for i in (1, 2, 3, 4)]
            X_WL = Pose(rotation_from_quaternion(q), p) * link.X_CL  # from the FMU and lwr_replay
            joint = joints[link.name]
            expected = X_W_parent * origin(joint) * Pose(axis_rotation(axis(joint), col("q[%d]" % k)[row]))
            worst_p = max(worst_p, math.dist(X_WL.p, expected.p))
            worst_r = max(worst_r, rotation_distance(X_WL.R, expected.R))
            checks += 1
            X_W_parent = X_WL
        flange = Pose(rotation_from_quaternion([col("flange.quat[%d]" % i)[row] for i in (1, 2, 3, 4)]),
                      [col("flange.p[%d]" % i)[row] for i in (1, 2, 3)])
        worst_p = max(worst_p, math.dist(flange.p, X_W_parent.p))
        worst_r = max(worst_r, rotation_distance(flange.R, X_W_parent.R))
    print("%d link frames over %d rows: worst position error %.3g m, orientation error %.3g rad"
          % (checks, len(result.time), worst_p, worst_r))
    if worst_p > TOLERANCE or worst_r > TOLERANCE:
        print("FAILED: the replay's link frames do not match the arm FMU's (tolerance %g)" % TOLERANCE)
        return 1
    print("passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
