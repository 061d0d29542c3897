"""Rigid-body poses for the replay: rotations as 3x3 row lists, quaternions (w, x, y, z).

A Pose X_AB is the pose of frame B in frame A: a point p_B maps to p_A = R p_B + p. Only what
the replay needs, in plain Python so that writing a replay needs nothing beyond python3.
"""

import math

IDENTITY_R = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


def matmul(a, b):
    return tuple(tuple(sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)) for i in range(3))


def matvec(a, v):
    return tuple(sum(a[i][k] * v[k] for k in range(3)) for i in range(3))


def transpose(a):
    return tuple(tuple(a[j][i] for j in range(3)) for i in range(3))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def rotation_from_rpy(roll, pitch, yaw):
    """URDF's fixed-axis roll, pitch, yaw [rad]: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return ((cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr),
            (sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr),
            (-sp, cp * sr, cp * cr))


def rotation_from_quaternion(q):
    """Rotation of a quaternion (w, x, y, z); normalised first, as the arm FMU's are unit."""
    w, x, y, z = q
    n = math.sqrt(w * w + x * x + y * y + z * z)
    if not n > 0.0:
        raise ValueError("zero quaternion")
    w, x, y, z = w / n, x / n, y / n, z / n
    return ((1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)),
            (2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)),
            (2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)))


def quaternion_from_rotation(r):
    """Unit quaternion (w, x, y, z) with w >= 0 of a rotation matrix (Shepperd's method)."""
    trace = r[0][0] + r[1][1] + r[2][2]
    if trace > 0.0:
        s = 2.0 * math.sqrt(1.0 + trace)
        q = (0.25 * s, (r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s, (r[1][0] - r[0][1]) / s)
    elif r[0][0] > r[1][1] and r[0][0] > r[2][2]:
        s = 2.0 * math.sqrt(1.0 + r[0][0] - r[1][1] - r[2][2])
        q = ((r[2][1] - r[1][2]) / s, 0.25 * s, (r[0][1] + r[1][0]) / s, (r[0][2] + r[2][0]) / s)
    elif r[1][1] > r[2][2]:
        s = 2.0 * math.sqrt(1.0 + r[1][1] - r[0][0] - r[2][2])
        q = ((r[0][2] - r[2][0]) / s, (r[0][1] + r[1][0]) / s, 0.25 * s, (r[1][2] + r[2][1]) / s)
    else:
        s = 2.0 * math.sqrt(1.0 + r[2][2] - r[0][0] - r[1][1])
        q = ((r[1][0] - r[0][1]) / s, (r[0][2] + r[2][0]) / s, (r[1][2] + r[2][1]) / s, 0.25 * s)
    n = math.sqrt(sum(c * c for c in q))
    q = tuple(c / n for c in q)
    return q if q[0] >= 0.0 else tuple(-c for c in q)


def rotation_from_two_vectors(a, b):
    """The smallest rotation taking unit vector a onto unit vector b."""
    c = dot(a, b)
    if c < -1.0 + 1e-12:
        # Half a turn about any axis normal to a.
        axis = cross(a, (1.0, 0.0, 0.0))
        if dot(axis, axis) < 1e-12:
            axis = cross(a, (0.0, 1.0, 0.0))
        n = math.sqrt(dot(axis, axis))
        x, y, z = (v / n for v in axis)
        return ((2 * x * x - 1, 2 * x * y, 2 * x * z), (2 * x * y, 2 * y * y - 1, 2 * y * z),
                (2 * x * z, 2 * y * z, 2 * z * z - 1))
    v = cross(a, b)
    k = 1.0 / (1.0 + c)
    vx = ((0.0, -v[2], v[1]), (v[2], 0.0, -v[0]), (-v[1], v[0], 0.0))
    vx2 = matmul(vx, vx)
    return tuple(tuple(IDENTITY_R[i][j] + vx[i][j] + k * vx2[i][j] for j in range(3)) for i in range(3))


class Pose:
    """X_AB: rotation R (3x3) and translation p [m] of frame B in frame A."""

    __slots__ = ("R", "p")

    def __init__(self, R=IDENTITY_R, p=(0.0, 0.0, 0.0)):
        self.R = tuple(tuple(float(v) for v in row) for row in R)
        self.p = tuple(float(v) for v in p)

    @staticmethod
    def from_xyz_rpy(xyz, rpy):
        return Pose(rotation_from_rpy(*rpy), xyz)

    def __mul__(self, other):
        return Pose(matmul(self.R, other.R), tuple(a + b for a, b in zip(matvec(self.R, other.p), self.p)))

    def inverse(self):
        Rt = transpose(self.R)
        return Pose(Rt, tuple(-v for v in matvec(Rt, self.p)))

    def transform_point(self, v):
        return tuple(a + b for a, b in zip(matvec(self.R, v), self.p))

    def quaternion(self):
        return quaternion_from_rotation(self.R)
