"""The contact scene (resources/scenes/*.xml, read by the ContactWorld FMU): the bodies with
their shapes in their CoM frames, and the obstacles with their shapes in the world frame.

Only what the page draws is read here; the contact library's reader (fmu_src/contact) is the
one that checks a scene completely. A robot in the scene brings its URDF links as bodies
first_body, first_body + 1, ... and its base as an obstacle, as that reader does.
"""

import os
import xml.etree.ElementTree as ET

from .errors import ReplayError
from .geometry import Pose, rotation_from_two_vectors
from .robot import read_urdf
from .shapes import Shape
from .xml_util import numbers, positive, where


class Body:
    def __init__(self, index, name, shapes, robot_link=None):
        self.index = index            # the contact world's 1-based body slot
        self.name = name
        self.shapes = shapes          # in the body's CoM frame C
        self.robot_link = robot_link  # 1-based link number in the robot, for robot bodies


class Obstacle:
    def __init__(self, name, shapes):
        self.name = name
        self.shapes = shapes          # in the world frame W


class Scene:
    def __init__(self, name, source, bodies, obstacles, robot=None):
        self.name = name
        self.source = source
        self.bodies = bodies
        self.obstacles = obstacles
        self.robot = robot


def _shape(source, e, plane_allowed):
    kind = e.tag
    if kind == "plane":
        if not plane_allowed:
            raise ReplayError("%s: a plane can be an obstacle, not part of a moving body" % where(source, e))
        normal = numbers(source, e, "normal", 3, (0, 0, 1))
        n = sum(v * v for v in normal) ** 0.5
        if not n > 1e-9:
            raise ReplayError("%s: attribute 'normal' must not be zero" % where(source, e))
        R = rotation_from_two_vectors((0.0, 0.0, 1.0), tuple(v / n for v in normal))
        return Shape("plane", Pose(R, numbers(source, e, "xyz", 3, (0, 0, 0))))
    X = Pose.from_xyz_rpy(numbers(source, e, "xyz", 3, (0, 0, 0)), numbers(source, e, "rpy", 3, (0, 0, 0)))
    if kind == "sphere":
        return Shape("sphere", X, radius=positive(source, e, "radius"))
    if kind in ("capsule", "cylinder"):
        return Shape(kind, X, radius=positive(source, e, "radius"), length=positive(source, e, "length"))
    if kind == "box":
        size = numbers(source, e, "size", 3)
        if not min(size) > 0.0:
            raise ReplayError("%s: box size must be three positive numbers" % where(source, e))
        return Shape("box", X, size=size)
    raise ReplayError("%s: unknown shape (known: sphere, capsule, cylinder, box%s)"
                      % (where(source, e), ", plane" if plane_allowed else ""))


def read_scene(path):
    try:
        root = ET.parse(path).getroot()
    except OSError as error:
        raise ReplayError("%s: cannot read the scene: %s" % (path, error.strerror)) from None
    except ET.ParseError as error:
        raise ReplayError("%s: malformed XML: %s" % (path, error)) from None
    if root.tag != "scene":
        raise ReplayError("%s: the root element must be <scene>, not <%s>" % (path, root.tag))
    folder = os.path.dirname(os.path.abspath(path))
    bodies, obstacles, robot = [], [], None
    for e in root:
        if not isinstance(e.tag, str):
            continue  # comments
        if e.tag == "robot":
            if robot is not None:
                raise ReplayError("%s: a scene has one robot" % where(path, e))
            description = e.get("description")
            if not description:
                raise ReplayError("%s: missing attribute 'description' (the robot's URDF)" % where(path, e))
            robot = read_urdf(os.path.join(folder, description))
            first = int(numbers(path, e, "first_body", 1, (1,))[0])
            if robot.base_shapes:
                obstacles.append(Obstacle(robot.base_link, robot.base_shapes))
            for i, link in enumerate(robot.links):
                bodies.append(Body(first + i, link.name, link.shapes, robot_link=i + 1))
        elif e.tag == "body":
            (index,) = numbers(path, e, "index", 1)
            shapes = [_shape(path, s, False) for s in e if isinstance(s.tag, str)]
            bodies.append(Body(int(index), e.get("name", "body %d" % index), shapes))
        elif e.tag == "obstacle":
            shapes = [_shape(path, s, True) for s in e if isinstance(s.tag, str)]
            obstacles.append(Obstacle(e.get("name", "obstacle"), shapes))
        elif e.tag == "ignore":
            pass  # which pairs touch does not change the drawing
        else:
            raise ReplayError("%s: unknown element <%s>" % (path, e.tag))
    seen = set()
    for b in bodies:
        if b.index < 1 or b.index in seen:
            raise ReplayError("%s: body index %d is not positive or is used twice" % (path, b.index))
        seen.add(b.index)
    bodies.sort(key=lambda b: b.index)
    return Scene(root.get("name", ""), path, bodies, obstacles, robot)
