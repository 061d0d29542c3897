"""The arm's collision shapes from its URDF, in the frames the arm FMU reports poses of.

The arm FMU outputs, per moving link k, the pose of the link's CoM frame C in the world. The
physics library (fmu_src/physics, SerialChain::from_description) builds that frame as this
module does: fixed joints fold a child link into the body it hangs from, the CoM is the
mass-weighted mean of the members' inertial origins, and C's axes are those of the first
member's <inertial><origin> (the link's own). A shape with pose H_LS in its link frame L (after
folding) is then at X_CS = X_LC^-1 H_LS in C. The page draws the shapes only, so the replay
writer reads the URDF itself instead of needing a build; tests/viewer checks these frames
against the arm FMU's outputs.
"""

import sys
import xml.etree.ElementTree as ET

from .errors import ReplayError
from .geometry import Pose
from .shapes import Shape
from .xml_util import numbers, positive, where


class Link:
    """One moving body of the chain: its URDF name, the names folded into it, and its
    collision shapes posed in its CoM frame C."""

    def __init__(self, name, folded, X_CL, shapes):
        self.name = name
        self.folded = folded
        self.X_CL = X_CL  # pose of the URDF link frame L in the CoM frame C
        self.shapes = shapes


class Robot:
    """The URDF's geometry: the moving links in chain order (link[1] first) and the shapes of
    the base, which is fixed to the world (posed in the world frame W)."""

    def __init__(self, name, source, base_link, base_shapes, links):
        self.name = name
        self.source = source
        self.base_link = base_link
        self.base_shapes = base_shapes
        self.links = links


def _origin(source, element):
    o = element.find("origin")
    if o is None:
        return Pose()
    return Pose.from_xyz_rpy(numbers(source, o, "xyz", 3, (0, 0, 0)), numbers(source, o, "rpy", 3, (0, 0, 0)))


def _collision_shapes(source, link):
    shapes = []
    for c in link.findall("collision"):
        g = c.find("geometry")
        if g is None:
            raise ReplayError("%s: missing <geometry>" % where(source, c))
        X = _origin(source, c)
        if g.find("sphere") is not None:
            shapes.append(Shape("sphere", X, radius=positive(source, g.find("sphere"), "radius")))
        elif g.find("cylinder") is not None:
            e = g.find("cylinder")
            shapes.append(Shape("cylinder", X, radius=positive(source, e, "radius"), length=positive(source, e, "length")))
        elif g.find("box") is not None:
            e = g.find("box")
            size = numbers(source, e, "size", 3)
            if not min(size) > 0.0:
                raise ReplayError("%s: box size must be three positive numbers" % where(source, e))
            shapes.append(Shape("box", X, size=size))
        # Meshes are not collision shapes of the contact model, so the physics skips them too.
    return shapes


def read_urdf(path):
    try:
        root = ET.parse(path).getroot()
    except OSError as error:
        raise ReplayError("%s: cannot read the robot description: %s" % (path, error.strerror)) from None
    except ET.ParseError as error:
        raise ReplayError("%s: malformed XML: %s" % (path, error)) from None
    return parse_urdf(root, path)


def parse_urdf(root, source):
    if root.tag != "robot":
        raise ReplayError("%s: the root element must be <robot>, not <%s>" % (source, root.tag))
    links = {}
    for link in root.findall("link"):
        name = link.get("name")
        if not name:
            raise ReplayError("%s: a <link> without a name" % source)
        links[name] = link
    parent_joint = {}
    child_joints = {}
    for joint in root.findall("joint"):
        parent = joint.find("parent")
        child = joint.find("child")
        if parent is None or child is None:
            raise ReplayError("%s: needs <parent> and <child>" % where(source, joint))
        p, c = parent.get("link"), child.get("link")
        for name in (p, c):
            if name not in links:
                raise ReplayError("%s: names unknown link '%s'" % (where(source, joint), name))
        if c in parent_joint:
            raise ReplayError("%s: link '%s' already has a parent joint (not a tree)" % (where(source, joint), c))
        parent_joint[c] = joint
        child_joints.setdefault(p, []).append(joint)
    roots = [n for n in links if n not in parent_joint]
    if len(roots) != 1:
        raise ReplayError("%s: a serial chain has exactly one root link, found %d" % (source, len(roots)))

    def fold(name, H, members, depth=0):
        """Collects the links fixed to `name` with their poses in the primary link frame, and
        returns the one moving joint through which the chain continues."""
        if depth > len(links):
            raise ReplayError("%s: the joints form a cycle" % source)
        members.append((links[name], H))
        following = None
        for joint in child_joints.get(name, []):
            kind = joint.get("type")
            if kind == "fixed":
                found = fold(joint.find("child").get("link"), H * _origin(source, joint), members, depth + 1)
            elif kind in ("revolute", "continuous", "prismatic"):
                found = joint
            else:
                raise ReplayError("%s: joint type '%s' is not supported" % (where(source, joint), kind))
            if found is not None:
                if following is not None:
                    raise ReplayError("%s: the chain branches at link '%s'" % (source, name))
                following = found
        return following

    members = []
    joint = fold(roots[0], Pose(), members)
    base_shapes = [s.placed(H) for link, H in members for s in _collision_shapes(source, link)]
    moving = []
    while joint is not None:
        name = joint.find("child").get("link")
        members = []
        following = fold(name, Pose(), members)
        mass_total = 0.0
        com = [0.0, 0.0, 0.0]
        axes = None
        for link, H in members:
            inertial = link.find("inertial")
            if inertial is None:
                continue
            mass = inertial.find("mass")
            if mass is None:
                raise ReplayError("%s: <inertial> without <mass>" % where(source, link))
            m = positive(source, mass, "value")
            X_L_inertial = H * _origin(source, inertial)
            if axes is None:
                axes = X_L_inertial.R
            mass_total += m
            com = [c + m * x for c, x in zip(com, X_L_inertial.p)]
        if not mass_total > 0.0:
            raise ReplayError("%s: link '%s' moves but has no mass" % (source, name))
        X_LC = Pose(axes, [c / mass_total for c in com])
        X_CL = X_LC.inverse()
        shapes = [s.placed(X_CL * H) for link, H in members for s in _collision_shapes(source, link)]
        moving.append(Link(name, [link.get("name") for link, _ in members[1:]], X_CL, shapes))
        joint = following
    if not moving:
        print("%s: warning: the robot has no moving joints" % source, file=sys.stderr)
    return Robot(root.get("name", ""), source, roots[0], base_shapes, moving)

