"""Collision shapes as the page draws them: a kind, its dimensions [m] and its pose in the
frame it is fixed to (a body's CoM frame C, or the world frame W for obstacles)."""

from .geometry import Pose

KINDS = ("sphere", "cylinder", "capsule", "box", "plane")


class Shape:
    """One primitive. Cylinders and capsules have their axis along the shape frame's z (URDF's
    convention), a plane is the shape frame's xy plane with its normal along z."""

    __slots__ = ("kind", "radius", "length", "size", "X")

    def __init__(self, kind, X=None, radius=0.0, length=0.0, size=(0.0, 0.0, 0.0)):
        if kind not in KINDS:
            raise ValueError("unknown shape kind " + kind)
        self.kind = kind
        self.X = X if X is not None else Pose()
        self.radius = float(radius)
        self.length = float(length)
        self.size = tuple(float(v) for v in size)

    def placed(self, X_parent):
        """The same shape posed in the parent frame: X_parent * X."""
        return Shape(self.kind, X_parent * self.X, self.radius, self.length, self.size)

    def to_json(self):
        out = {"kind": self.kind, "p": [round(v, 6) for v in self.X.p], "q": [round(v, 7) for v in self.X.quaternion()]}
        if self.kind in ("sphere", "cylinder", "capsule"):
            out["radius"] = round(self.radius, 6)
        if self.kind in ("cylinder", "capsule"):
            out["length"] = round(self.length, 6)
        if self.kind == "box":
            out["size"] = [round(v, 6) for v in self.size]
        return out
