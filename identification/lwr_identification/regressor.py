"""The inverse dynamics as a linear function of the inertial parameters, and its base parameters.

Per moving body i, the ten standard inertial parameters, in the body's link frame L_i:
    phi_i = (m, m c_x, m c_y, m c_z, Ixx, Ixy, Ixz, Iyy, Iyz, Izz)
[kg, kg m, kg m^2]: the mass, the first moments (c the centre of mass), and the inertia tensor
about the link frame's origin (not about the CoM). In these coordinates the wrench a body needs
for its motion is linear in phi_i, so the joint torques are
    tau = Y(q, qd, qdd) phi,     phi = (phi_1, ..., phi_n)
and regressor() is Y, computed by the same recursion as robot.rnea() (forward pass of velocities
and accelerations; backward pass that carries each body's wrench down to the joints), so that
Y phi equals rnea() (tests/identification checks both against lwr::physics::rnea).

Not every direction of phi moves the torques: a serial chain has fewer base parameters than
10 n (43 of 70 for the LWR). base_parameters() finds them by a pivoted QR decomposition of the
regressor at random states (Gautier's numerical method): Y phi = Y_b (K phi) for every state,
with Y_b a subset of the columns of Y and K a fixed matrix.

Physical consistency (Wensing, Kim and Slotine, IEEE RA-L 2018): a body's parameters describe
a real mass distribution exactly when its pseudo-inertia matrix
    J = [[Sigma, h], [h^T, m]],  Sigma = tr(I)/2 * E - I,  h = m c
is positive definite; this implies positive mass, positive definite inertia about the CoM and
the triangle inequalities of its principal moments.
"""

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from .robot import GRAVITY_W, link_motions

PARAMETERS_PER_BODY = 10
PARAMETER_NAMES = ("m", "mcx", "mcy", "mcz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz")
_INERTIA_INDEX = ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))


def parameter_names(chain):
    """'m@lwr_1_link', ... for every standard parameter of the chain, in phi's order."""
    return [f"{p}@{body.name}" for body in chain.bodies for p in PARAMETER_NAMES]


def _skew(v):
    """Cross-product matrices of vectors (shape (..., 3) -> (..., 3, 3)): skew(a) b = a x b."""
    z = np.zeros(v.shape[:-1])
    return np.stack([np.stack([z, -v[..., 2], v[..., 1]], -1),
                     np.stack([v[..., 2], z, -v[..., 0]], -1),
                     np.stack([-v[..., 1], v[..., 0], z], -1)], -2)


def _inertia_times(v):
    """L(v) with I v = L(v) (Ixx, Ixy, Ixz, Iyy, Iyz, Izz) for a symmetric I: shape (..., 3, 6)."""
    x, y, z = v[..., 0], v[..., 1], v[..., 2]
    o = np.zeros_like(x)
    return np.stack([np.stack([x, y, z, o, o, o], -1),
                     np.stack([o, x, o, y, z, o], -1),
                     np.stack([o, o, x, o, y, z], -1)], -2)


def regressor(chain, q, qd, qdd, gravity=GRAVITY_W):
    """Y with tau = Y phi: shape (n, dof, 10 dof) for n samples of q, qd, qdd (shape (n, dof))."""
    rotations, wrench_regressors = [], []
    for R, w, wd, a in link_motions(chain, q, qd, qdd, gravity, "regressor"):
        n = w.shape[0]
        # The wrench about the link origin, (moment; force), as a (6, 10) matrix times phi_i:
        #   force  = m a + wd x h + w x (w x h)
        #   moment = I wd + w x (I w) + h x a
        A = np.zeros((n, 6, PARAMETERS_PER_BODY))
        A[:, 3:, 0] = a
        A[:, 3:, 1:4] = _skew(wd) + _skew(w) @ _skew(w)
        A[:, :3, 1:4] = -_skew(a)
        A[:, :3, 4:10] = _inertia_times(wd) + _skew(w) @ _inertia_times(w)
        wrench_regressors.append(A)
        rotations.append(R)
    dof = chain.dof
    Y = np.zeros((n, dof, PARAMETERS_PER_BODY * dof))
    for i in range(dof):
        # Body i's wrench, carried down joint by joint into each frame j <= i: tau_j = axis_j . moment.
        W = wrench_regressors[i]
        cols = slice(PARAMETERS_PER_BODY * i, PARAMETERS_PER_BODY * (i + 1))
        for j in range(i, -1, -1):
            Y[:, j, cols] = np.einsum("k,nkp->np", chain.joints[j].axis, W[:, :3, :])
            if j > 0:
                R, p = rotations[j], chain.joints[j].p_parent_joint
                force = np.einsum("nij,njp->nip", R, W[:, 3:, :])
                moment = np.einsum("nij,njp->nip", R, W[:, :3, :]) + np.einsum("ij,njp->nip", _skew(p), force)
                W = np.concatenate([moment, force], axis=1)
    return Y


def body_parameters(mass, com, inertia_com):
    """phi_i of a body from its mass [kg], CoM [m] and inertia about the CoM [kg m^2] (link frame)."""
    c = np.asarray(com, dtype=float)
    I = np.asarray(inertia_com, dtype=float) + mass * (np.dot(c, c) * np.eye(3) - np.outer(c, c))
    return np.array([mass, *(mass * c)] + [I[a, b] for a, b in _INERTIA_INDEX])


def chain_parameters(chain):
    """phi of a chain (its bodies' parameters stacked, shape (10 dof,))."""
    return np.concatenate([body_parameters(b.mass, b.com, b.inertia_com) for b in chain.bodies])


def inertia_about_origin(phi_i):
    p = phi_i
    return np.array([[p[4], p[5], p[6]], [p[5], p[7], p[8]], [p[6], p[8], p[9]]])


def body_from_parameters(phi_i):
    """(mass, com, inertia about the CoM) of a body's phi_i. Raises ValueError when m <= 0."""
    m = float(phi_i[0])
    if not m > 0.0:
        raise ValueError(f"a body with mass {m} kg")
    c = np.asarray(phi_i[1:4], dtype=float) / m
    I_com = inertia_about_origin(phi_i) - m * (np.dot(c, c) * np.eye(3) - np.outer(c, c))
    return m, c, 0.5 * (I_com + I_com.T)


def _pseudo_inertia_map():
    """L (16, 10) with vec(J) = L phi_i (row-major vec of the symmetric 4x4 J)."""
    L = np.zeros((4, 4, PARAMETERS_PER_BODY))
    L[3, 3, 0] = 1.0
    for a in range(3):
        L[a, 3, 1 + a] = L[3, a, 1 + a] = 1.0
    for k, (a, b) in enumerate(_INERTIA_INDEX):
        L[a, b, 4 + k] -= 1.0
        if a != b:
            L[b, a, 4 + k] -= 1.0
        else:
            for d in range(3):  # Sigma = tr(I)/2 E - I
                L[d, d, 4 + k] += 0.5
    return L.reshape(16, PARAMETERS_PER_BODY)


PSEUDO_INERTIA_MAP = _pseudo_inertia_map()


def pseudo_inertia(phi_i):
    """The 4x4 pseudo-inertia matrix J of a body's parameters (positive definite iff consistent)."""
    return (PSEUDO_INERTIA_MAP @ np.asarray(phi_i, dtype=float)).reshape(4, 4)


@dataclass
class Consistency:
    """The physical-consistency checks of one body's parameters."""
    mass: float                   # [kg]
    principal_moments: np.ndarray  # about the CoM, ascending [kg m^2]
    pseudo_inertia_min_eigenvalue: float  # of J [kg m^2], > 0 for a consistent body
    triangle_margin: float        # min over (a, b, c) of (I_a + I_b - I_c), > 0

    @property
    def consistent(self):
        return (self.mass > 0.0 and self.principal_moments[0] > 0.0 and self.triangle_margin > 0.0
                and self.pseudo_inertia_min_eigenvalue > 0.0)


def consistency(phi_i):
    J = pseudo_inertia(phi_i)
    m = float(phi_i[0])
    lam_J = float(np.linalg.eigvalsh(J)[0])
    if m > 0.0:
        _, _, I_com = body_from_parameters(phi_i)
        moments = np.linalg.eigvalsh(I_com)
        margin = float(moments[0] + moments[1] - moments[2])
    else:
        moments, margin = np.full(3, np.nan), float("nan")
    return Consistency(mass=m, principal_moments=moments, pseudo_inertia_min_eigenvalue=lam_J, triangle_margin=margin)


@dataclass
class BaseParameters:
    """The base parameters of a chain: Y phi = Y[..., columns] (K phi) at every state."""
    columns: np.ndarray   # indices of the independent columns of Y (the base regressor's)
    K: np.ndarray         # (rank, 10 dof): base parameters = K phi
    names: list           # a readable name per base parameter (its leading standard parameter)

    @property
    def count(self):
        return len(self.columns)

    def regressor(self, Y):
        """The base regressor Y_b of a regressor Y (shape (n, dof, rank))."""
        return Y[..., self.columns]


def base_parameters(chain, samples=400, seed=0, tolerance=1e-8):
    """The base parameters from the regressor at random states (uniform angles over a turn,
    rates in [-3, 3] rad/s, accelerations in [-10, 10] rad/s^2): pivoted QR, the columns whose
    diagonal entry of R is above tolerance times the largest are the base set, and the others are
    written as linear combinations of them (K = [I, R1^-1 R2] in pivoted order)."""
    rng = np.random.default_rng(seed)
    dof = chain.dof
    q = rng.uniform(-np.pi, np.pi, (samples, dof))
    qd = rng.uniform(-3.0, 3.0, (samples, dof))
    qdd = rng.uniform(-10.0, 10.0, (samples, dof))
    Y = regressor(chain, q, qd, qdd).reshape(samples * dof, -1)
    # Columns scaled to unit norm first, so that a column's size (kg against kg m^2) does not
    # decide whether it is independent.
    # (A column of round-off only, such as the first body's parameters that no joint feels, is
    # set to zero rather than blown up to unit norm.)
    norms = np.linalg.norm(Y, axis=0)
    zero = norms <= 1e-9 * norms.max()
    scale = np.where(zero, 1.0, norms)
    Y = np.where(zero[None, :], 0.0, Y)
    _, R, P = scipy.linalg.qr(Y / scale, mode="economic", pivoting=True)
    d = np.abs(np.diag(R))
    rank = int(np.sum(d > tolerance * d[0]))
    R1, R2 = R[:rank, :rank], R[:rank, rank:]
    beta = scipy.linalg.solve_triangular(R1, R2)  # dependent (scaled) columns in terms of the base ones
    K = np.zeros((rank, Y.shape[1]))
    base, dependent = P[:rank], P[rank:]
    K[:, base] = np.eye(rank)
    # Y_s[:, dep] = Y_s[:, base] beta with Y_s = Y / scale, so Y phi = Y[:, base] (phi_base + ...).
    K[:, dependent] = beta * scale[dependent][None, :] / scale[base][:, None]
    names = parameter_names(chain)
    order = np.argsort(base)
    return BaseParameters(columns=base[order], K=K[order], names=[names[c] for c in base[order]])
