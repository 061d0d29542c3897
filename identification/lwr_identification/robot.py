"""Inverse dynamics of a serial arm from its URDF, vectorised over samples (numpy).

The same model as lwr::physics (fmu_src/physics): a serial chain of rigid links, fixed joints
folded into their parent body, gravity (0, 0, -9.81) m/s^2 in the world (= root link) frame.
tests/identification checks rnea() here against lwr::physics::rnea to 1e-9 N m, so the
identification fits the model the FMU integrates, not a look-alike.

Frames: each moving body i has its URDF link frame L_i; joint i turns L_i about the unit
axis a_i (in L_i) relative to the joint frame placed at the joint's <origin> in the parent.
"""

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

import numpy as np

GRAVITY_W = np.array([0.0, 0.0, -9.81])  # [m/s^2], the FMU's default gravity parameter


class DescriptionError(Exception):
    """A URDF that does not describe a serial chain this module can use."""


@dataclass
class Joint:
    name: str
    R_parent_joint: np.ndarray  # rotation of the joint frame in the parent body's link frame
    p_parent_joint: np.ndarray  # [m] its origin, in the parent body's link frame
    axis: np.ndarray            # unit axis, in the joint (= child link) frame
    damping: float              # URDF <dynamics damping> [N m s/rad]
    friction: float             # URDF <dynamics friction> [N m]
    lower: float                # [rad]; lower == upper when there is no limit
    upper: float


@dataclass
class Body:
    name: str              # the URDF link of the moving joint; the body frame is its link frame
    mass: float            # [kg]
    com: np.ndarray        # [m] centre of mass, in the body's link frame
    inertia_com: np.ndarray  # [kg m^2] about the CoM, in the link frame's axes
    links: list = field(default_factory=list)  # URDF links with an <inertial> folded into it (fixed joints)


@dataclass
class Chain:
    name: str
    joints: list = field(default_factory=list)
    bodies: list = field(default_factory=list)

    @property
    def dof(self):
        return len(self.joints)


def _floats(text, count, where):
    try:
        values = [float(x) for x in (text or "").split()]
    except ValueError:
        raise DescriptionError(f"{where}: '{text}' is not {count} numbers") from None
    if len(values) != count or not all(np.isfinite(values)):
        raise DescriptionError(f"{where}: '{text}' is not {count} finite numbers")
    return np.array(values)


def _rpy(r, p, y):
    """URDF fixed-axis roll-pitch-yaw: R = Rz(y) Ry(p) Rx(r)."""
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def _number(element, attribute, where, default=None):
    """A finite number from an attribute (default when absent, if one is given)."""
    text = element.get(attribute)
    if text is None:
        if default is None:
            raise DescriptionError(f"{where}: no attribute '{attribute}'")
        return default
    try:
        value = float(text)
    except ValueError:
        raise DescriptionError(f"{where}: {attribute}=\"{text}\" is not a number") from None
    if not np.isfinite(value):
        raise DescriptionError(f"{where}: {attribute}=\"{text}\" is not finite")
    return value


def _link_of(joint, tag, where):
    e = joint.find(tag)
    if e is None or not e.get("link"):
        raise DescriptionError(f"{where}: no <{tag} link=...>")
    return e.get("link")


def _origin(element, where):
    o = element.find("origin")
    if o is None:
        return np.eye(3), np.zeros(3)
    xyz = _floats(o.get("xyz", "0 0 0"), 3, where + " <origin xyz>")
    rpy = _floats(o.get("rpy", "0 0 0"), 3, where + " <origin rpy>")
    return _rpy(*rpy), xyz


def read_urdf(path):
    """Reads a serial chain from a URDF file (revolute and continuous joints, fixed joints
    folded into their parent body). Raises DescriptionError with the file and the element."""
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise DescriptionError(f"{path}: {e}") from e
    links = {}
    for link in root.findall("link"):
        name = link.get("name")
        inertial = link.find("inertial")
        if inertial is None:
            links[name] = None
            continue
        where = f"{path}: <link name=\"{name}\"> <inertial>"
        R, p = _origin(inertial, where)
        m = inertial.find("mass")
        i = inertial.find("inertia")
        if m is None or i is None:
            raise DescriptionError(f"{where}: needs <mass> and <inertia>")
        mass = _number(m, "value", where + " <mass>")
        if mass < 0.0:
            raise DescriptionError(f"{where} <mass>: negative mass {mass}")
        c = {k: _number(i, k, where + " <inertia>", 0.0) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}
        I = np.array([[c["ixx"], c["ixy"], c["ixz"]], [c["ixy"], c["iyy"], c["iyz"]], [c["ixz"], c["iyz"], c["izz"]]])
        links[name] = (mass, p, R @ I @ R.T)
    children = {}
    has_parent = set()
    for j in root.findall("joint"):
        where = f"{path}: <joint name=\"{j.get('name')}\">"
        parent, child = _link_of(j, "parent", where), _link_of(j, "child", where)
        for link in (parent, child):
            if link not in links:
                raise DescriptionError(f"{where}: no <link name=\"{link}\">")
        if child in has_parent:
            raise DescriptionError(f"{where}: link '{child}' already has a parent joint")
        children.setdefault(parent, []).append(j)
        has_parent.add(child)
    roots = [n for n in links if n not in has_parent]
    if len(roots) != 1:
        raise DescriptionError(f"{path}: {len(roots)} root links; a serial chain has exactly one")

    chain = Chain(name=root.get("name", ""))
    # Walk down: fixed joints compose into the placement of the next moving joint and fold
    # their child's inertia into the current body (expressed in the body's link frame).
    body_name = roots[0]
    R_body_link, p_body_link = np.eye(3), np.zeros(3)  # pose of the current link in the body frame
    link = roots[0]
    pending = []  # (mass, com, inertia, link name) folded into the current body
    while True:
        if links.get(link) is not None:
            mass, c, I = links[link]
            pending.append((mass, R_body_link @ c + p_body_link, R_body_link @ I @ R_body_link.T, link))
        kids = children.get(link, [])
        if len(kids) > 1:
            raise DescriptionError(f"{path}: the chain branches at link '{link}'")
        if not kids or kids[0].get("type") != "fixed":
            # The current body is complete (the base's inertia never matters).
            if chain.joints:
                chain.bodies.append(_combine(body_name, pending, f"{path}: <link name=\"{body_name}\">"))
            if not kids:
                break
        j = kids[0]
        kind = j.get("type")
        where = f"{path}: <joint name=\"{j.get('name')}\">"
        R, p = _origin(j, where)
        if kind == "fixed":
            p_body_link = R_body_link @ p + p_body_link
            R_body_link = R_body_link @ R
            link = j.find("child").get("link")
            continue
        if kind not in ("revolute", "continuous"):
            raise DescriptionError(f"{where}: type '{kind}' is not supported here (revolute, continuous, fixed)")
        axis_e = j.find("axis")
        axis = _floats(axis_e.get("xyz"), 3, where + " <axis>") if axis_e is not None else np.array([1.0, 0, 0])
        if not np.linalg.norm(axis) > 0.0:
            raise DescriptionError(f"{where} <axis>: a zero axis")
        axis = axis / np.linalg.norm(axis)
        dyn = j.find("dynamics")
        lim = j.find("limit")
        has_limits = lim is not None and kind == "revolute"
        damping = _number(dyn, "damping", where + " <dynamics>", 0.0) if dyn is not None else 0.0
        friction = _number(dyn, "friction", where + " <dynamics>", 0.0) if dyn is not None else 0.0
        if damping < 0.0 or friction < 0.0:
            raise DescriptionError(f"{where} <dynamics>: negative damping or friction")
        chain.joints.append(Joint(
            name=j.get("name"), R_parent_joint=R_body_link @ R, p_parent_joint=R_body_link @ p + p_body_link,
            axis=axis, damping=damping, friction=friction,
            lower=_number(lim, "lower", where + " <limit>", 0.0) if has_limits else 0.0,
            upper=_number(lim, "upper", where + " <limit>", 0.0) if has_limits else 0.0))
        link = j.find("child").get("link")
        body_name = link
        R_body_link, p_body_link = np.eye(3), np.zeros(3)
        pending = []
    if len(chain.bodies) != len(chain.joints):
        raise DescriptionError(f"{path}: internal error: {len(chain.bodies)} bodies for {len(chain.joints)} joints")
    return chain


def _combine(name, parts, where):
    """One rigid body from point masses with inertias about their CoMs (parallel axis theorem)."""
    mass = sum(m for m, _, _, _ in parts)
    if not mass > 0.0:
        raise DescriptionError(f"{where}: a moving body needs an <inertial> with a positive mass")
    com = sum(m * c for m, c, _, _ in parts) / mass
    I = np.zeros((3, 3))
    for m, c, Ic, _ in parts:
        d = c - com
        I += Ic + m * (np.dot(d, d) * np.eye(3) - np.outer(d, d))
    return Body(name=name, mass=mass, com=com, inertia_com=I, links=[link for _, _, _, link in parts])


def rotation_about(axis, q):
    """Rotations by angles q (shape (n,)) about one unit axis: shape (n, 3, 3) (Rodrigues)."""
    K = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    s, c = np.sin(q)[:, None, None], np.cos(q)[:, None, None]
    return np.eye(3) + s * K + (1.0 - c) * (K @ K)


def link_motions(chain, q, qd, qdd, gravity=GRAVITY_W, who="rnea"):
    """The forward pass of the Newton-Euler recursion, shared by rnea() and the regressor: for
    each joint i, (R_{parent, i}, w, wd, a), each quantity in link i's frame, per sample: angular
    velocity w, angular acceleration wd, linear acceleration a of the frame origin (gravity as an
    upward acceleration of the base, so that it needs no separate term). q, qd, qdd: shape
    (n, dof); `who` names the caller in the error for arrays of the wrong shape."""
    q, qd, qdd = (np.atleast_2d(np.asarray(x, dtype=float)) for x in (q, qd, qdd))
    n, dof = q.shape
    if dof != chain.dof or qd.shape != q.shape or qdd.shape != q.shape:
        raise ValueError(f"{who}: expected ({n}, {chain.dof}) arrays, got {q.shape}, {qd.shape}, {qdd.shape}")
    cross = np.cross
    w = np.zeros((n, 3))
    wd = np.zeros((n, 3))
    a = np.tile(-np.asarray(gravity, dtype=float), (n, 1))
    for i, joint in enumerate(chain.joints):
        R = joint.R_parent_joint @ rotation_about(joint.axis, q[:, i])  # R_{parent, i}, (n, 3, 3)
        p = joint.p_parent_joint
        # a of the new origin, still in parent axes, then everything into body i's axes.
        a_parent = a + cross(wd, p) + cross(w, cross(w, p))
        Rt = np.transpose(R, (0, 2, 1))
        w_in = np.einsum("nij,nj->ni", Rt, w)
        wd_in = np.einsum("nij,nj->ni", Rt, wd)
        a = np.einsum("nij,nj->ni", Rt, a_parent)
        s = joint.axis[None, :]
        w = w_in + s * qd[:, i:i + 1]
        wd = wd_in + s * qdd[:, i:i + 1] + cross(w_in, s * qd[:, i:i + 1])
        yield R, w, wd, a


def rnea(chain, q, qd, qdd, gravity=GRAVITY_W):
    """Inverse dynamics tau = M(q) qdd + C(q, qd) qd + g(q) [N m], per sample.
    q, qd, qdd: shape (n, dof) [rad, rad/s, rad/s^2]; gravity [m/s^2] in the world frame.
    Friction is not included (see friction.py)."""
    cross = np.cross
    R_list, F_list, N_list = [], [], []
    for body, (R, w, wd, a) in zip(chain.bodies, link_motions(chain, q, qd, qdd, gravity, "rnea")):
        c = body.com
        a_com = a + cross(wd, c) + cross(w, cross(w, c))
        I = body.inertia_com
        F_list.append(body.mass * a_com)
        N_list.append(wd @ I.T + cross(w, w @ I.T))
        R_list.append(R)
    # Backward pass: the wrench f, nn that body i receives through joint i, about its origin.
    n, dof = F_list[0].shape[0], chain.dof
    tau = np.zeros((n, dof))
    f_child = np.zeros((n, 3))
    n_child = np.zeros((n, 3))
    for i in reversed(range(dof)):
        body = chain.bodies[i]
        f = F_list[i].copy()
        nn = N_list[i] + cross(np.broadcast_to(body.com, f.shape), F_list[i])
        if i + 1 < dof:
            R = R_list[i + 1]
            p = chain.joints[i + 1].p_parent_joint
            f_c = np.einsum("nij,nj->ni", R, f_child)
            f += f_c
            nn += np.einsum("nij,nj->ni", R, n_child) + cross(np.broadcast_to(p, f_c.shape), f_c)
        tau[:, i] = nn @ chain.joints[i].axis
        f_child, n_child = f, nn
    return tau
