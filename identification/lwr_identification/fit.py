"""The fits: friction and sensor offsets alone, base parameters by ordinary least squares, and
the physically consistent inertial parameters regularised toward the robot description.

Measurement model, per joint j and sample k:
    tau_measured = Y(q, qd, qdd) phi + F(qd) f + offset
Y phi is the rigid-body inverse dynamics (regressor.py), F f the joint friction
(friction.py, a few coefficients per joint), and the offset the torque sensor's zero error.

The consistent fit solves the convex problem
    minimise   (1/N) sum_k |tau_k - Y_k phi - F_k f - offset|^2
               + lambda sum_i |J0_i^(-1/2) (J_i(phi) - J0_i) J0_i^(-1/2)|_F^2
    subject to J_i(phi) - margin J0_i positive semidefinite for every body i,
               the friction coefficients that must be >= 0 are,
over N samples (all joints), with J_i the pseudo-inertia of body i and J0_i that of the
description's values. The regulariser is the second-order form of the distance between mass
distributions that Lee and Park ("Geometric robot dynamic identification", 2018) derive from the
pseudo-inertia: it does not depend on the units or on the link frames, and it leaves what the
data determine (the base parameters) to the data and the rest at the description's values.
sqrt(lambda) [N m] is the RMS torque error the fit may trade for a 100 % change of a body.
A quadratic objective with linear matrix inequalities is a semidefinite program: cvxopt's coneqp.
"""

from dataclasses import dataclass, field

import numpy as np

from . import regressor as rg
from .friction import FrictionModel

CONSISTENCY_MARGIN = 1e-3  # J_i >= margin * J0_i: strictly consistent, whatever the solver's tolerance


class FitError(Exception):
    """A fit that cannot be done (too little data, the solver failed), with the reason."""


@dataclass
class Samples:
    """Stacked samples of one or more recordings: what every fit takes."""
    Y: np.ndarray     # (n, dof, 10 dof) inertial regressor
    q: np.ndarray     # (n, dof)
    qd: np.ndarray    # (n, dof)
    tau: np.ndarray   # (n, dof) measured torques

    @property
    def count(self):
        return self.tau.shape[0]

    @staticmethod
    def stack(parts):
        parts = [p for p in parts if p.count]
        if not parts:
            raise FitError("no samples to fit")
        return Samples(*(np.concatenate([getattr(p, a) for p in parts]) for a in ("Y", "q", "qd", "tau")))

    def rows(self, mask):
        return Samples(self.Y[mask], self.q[mask], self.qd[mask], self.tau[mask])


@dataclass
class Model:
    """A model of the measured torques: rigid body (standard or base parameters), friction,
    sensor offsets. predict() gives tau_measured."""
    name: str
    summary: str
    phi: np.ndarray = None                # standard parameters (10 dof), or None with base_theta
    friction: FrictionModel = None        # None: no friction
    coefficients: np.ndarray = None       # (dof, terms)
    offset: np.ndarray = None             # (dof,) [N m]
    base: rg.BaseParameters = None        # for a model identified as base parameters only
    base_theta: np.ndarray = None
    fitted: bool = True                   # False: taken as it is (not fitted to the data)
    regularisation: float = None          # lambda of the consistent fit
    notes: dict = field(default_factory=dict)

    def rigid_body(self, samples):
        if self.base_theta is not None:
            return self.base.regressor(samples.Y) @ self.base_theta
        return samples.Y @ self.phi

    def friction_torque(self, qd):
        if self.friction is None:
            return np.zeros_like(qd)
        return self.friction.torque(qd, self.coefficients)

    def predict(self, samples):
        tau = self.rigid_body(samples) + self.friction_torque(samples.qd)
        if self.offset is not None:
            tau = tau + self.offset
        return tau


def _friction_block(friction, qd, dof):
    """Columns of the friction coefficients and offsets in the stacked (n dof) rows: each joint's
    terms act on its own equation only. Returns (n, dof, dof (terms + 1))."""
    n = qd.shape[0]
    k = len(friction.terms) if friction else 0
    F = friction.columns(qd) if friction else np.zeros((n, dof, 0))
    cols = np.concatenate([F, np.ones((n, dof, 1))], axis=-1)  # + offset
    block = np.zeros((n, dof, dof * (k + 1)))
    for j in range(dof):
        block[:, j, j * (k + 1):(j + 1) * (k + 1)] = cols[:, j, :]
    return block


def _split_friction(x, friction, dof):
    k = len(friction.terms) if friction else 0
    x = x.reshape(dof, k + 1)
    return x[:, :k], x[:, k]


def _nonnegative_indices(friction, dof, first):
    if friction is None:
        return []
    k = len(friction.terms)
    return [first + j * (k + 1) + t for j in range(dof) for t, nn in enumerate(friction.nonnegative()) if nn]


def _solve_qp(H, g, nonnegative, lmi=None):
    """minimise x^T H x - 2 g^T x with x[nonnegative] >= 0 and, for each (G, h0) in lmi,
    mat(G x + h0) positive semidefinite (4x4). Variables are scaled to unit diagonal of H first."""
    import cvxopt
    import cvxopt.solvers
    n = H.shape[0]
    scale = np.sqrt(np.maximum(np.diag(H), 1e-300))
    Hs = H / np.outer(scale, scale)
    gs = g / scale
    G_rows, h_rows, dims = [], [], {"l": len(nonnegative), "q": [], "s": []}
    for i in nonnegative:
        row = np.zeros(n)
        row[i] = -1.0 / scale[i]
        G_rows.append(row[None, :])
        h_rows.append(np.zeros(1))
    for G, h0 in lmi or []:
        # cvxopt: s = h - G x in the cone; here s = vec(G x + h0).
        G_rows.append(-G / scale[None, :])
        h_rows.append(h0)
        dims["s"].append(4)
    options = {"show_progress": False, "abstol": 1e-10, "reltol": 1e-10, "feastol": 1e-10, "maxiters": 200}
    if G_rows:
        sol = cvxopt.solvers.coneqp(cvxopt.matrix(2.0 * Hs), cvxopt.matrix(-2.0 * gs),
                                    cvxopt.matrix(np.vstack(G_rows)), cvxopt.matrix(np.concatenate(h_rows)),
                                    dims=dims, options=options)
    else:
        sol = cvxopt.solvers.coneqp(cvxopt.matrix(2.0 * Hs), cvxopt.matrix(-2.0 * gs), options=options)
    if sol["status"] != "optimal":
        # cvxopt stops at "unknown" when it cannot improve further; accept a solution that is
        # feasible to its tolerance, refuse anything else.
        if sol["x"] is None or sol["status"] != "unknown" or sol["primal infeasibility"] is None \
                or sol["primal infeasibility"] > 1e-6:
            raise FitError(f"the semidefinite program was not solved ({sol['status']})")
    return np.array(sol["x"]).ravel() / scale


def fit_friction_only(samples, prior_phi, friction, name="friction_only", summary=None):
    """Friction coefficients and offsets on the residual of the description's rigid body."""
    dof = samples.tau.shape[1]
    residual = samples.tau - samples.Y @ prior_phi
    A = _friction_block(friction, samples.qd, dof).reshape(-1, dof * (len(friction.terms) + 1))
    b = residual.reshape(-1)
    N = samples.count
    x = _solve_qp(A.T @ A / N, A.T @ b / N, _nonnegative_indices(friction, dof, 0))
    coefficients, offset = _split_friction(x, friction, dof)
    return Model(name=name, summary=summary or f"description's rigid body + {friction.name} friction + offsets",
                 phi=np.array(prior_phi, dtype=float), friction=friction, coefficients=coefficients, offset=offset)


def fit_base_ols(samples, base, friction, name="base_parameters_ols"):
    """Base parameters, friction and offsets by ordinary least squares: nothing keeps the
    parameters physical or near the description (the textbook identification)."""
    dof = samples.tau.shape[1]
    A = np.concatenate([base.regressor(samples.Y), _friction_block(friction, samples.qd, dof)], axis=-1)
    A = A.reshape(samples.count * dof, -1)
    x, *_ = np.linalg.lstsq(A, samples.tau.reshape(-1), rcond=None)
    coefficients, offset = _split_friction(x[base.count:], friction, dof)
    return Model(name=name, summary=f"base parameters by least squares (unconstrained) + {friction.name} + offsets",
                 base=base, base_theta=x[:base.count], friction=friction, coefficients=coefficients, offset=offset)


def regulariser(prior_phi):
    """M with sum_i |J0_i^(-1/2) (J_i - J0_i) J0_i^(-1/2)|_F^2 = |M (phi - prior_phi)|^2."""
    bodies = len(prior_phi) // rg.PARAMETERS_PER_BODY
    M = np.zeros((16 * bodies, len(prior_phi)))
    for i in range(bodies):
        cols = slice(rg.PARAMETERS_PER_BODY * i, rg.PARAMETERS_PER_BODY * (i + 1))
        J0 = rg.pseudo_inertia(prior_phi[cols])
        w, V = np.linalg.eigh(J0)
        if not w[0] > 0.0:
            raise FitError(f"body {i + 1} of the description is not physically consistent (its pseudo-inertia has "
                           f"eigenvalue {w[0]:.3g}); it cannot be the prior of a consistent fit")
        W = V @ np.diag(w ** -0.5) @ V.T
        M[16 * i:16 * (i + 1), cols] = np.kron(W, W) @ rg.PSEUDO_INERTIA_MAP
    return M


class ConsistentFit:
    """The consistent, regularised fit for one friction model on one set of samples; the normal
    equations are formed once, so that fits for several lambdas cost one solve each."""

    def __init__(self, samples, prior_phi, friction, margin=CONSISTENCY_MARGIN):
        self.dof = samples.tau.shape[1]
        self.prior = np.array(prior_phi, dtype=float)
        self.friction = friction
        self.margin = margin
        n_phi = len(self.prior)
        # Unknowns: delta = phi - prior, then friction coefficients and offsets.
        A = np.concatenate([samples.Y, _friction_block(friction, samples.qd, self.dof)], axis=-1)
        A = A.reshape(samples.count * self.dof, -1)
        b = (samples.tau - samples.Y @ self.prior).reshape(-1)
        N = samples.count
        self.AtA = A.T @ A / N
        self.Atb = A.T @ b / N
        M = regulariser(self.prior)
        self.MtM = np.zeros_like(self.AtA)
        self.MtM[:n_phi, :n_phi] = M.T @ M
        self.nonnegative = _nonnegative_indices(friction, self.dof, n_phi)
        # A coefficient held at zero has a zero column: a unit diagonal keeps the program
        # definite and its solution at zero (solve() then sets it exactly).
        k = len(friction.terms)
        self.fixed_zero = [n_phi + j * (k + 1) + t for j, t in friction.fixed_zero(self.dof)]
        for i in self.fixed_zero:
            self.AtA[i, i] += 1.0
        self.lmi = []
        for i in range(n_phi // rg.PARAMETERS_PER_BODY):
            G = np.zeros((16, A.shape[1]))
            cols = slice(rg.PARAMETERS_PER_BODY * i, rg.PARAMETERS_PER_BODY * (i + 1))
            G[:, cols] = rg.PSEUDO_INERTIA_MAP
            # J(prior + delta) - margin J0 = L delta + (1 - margin) J0 >= 0
            self.lmi.append((G, (1.0 - margin) * (rg.PSEUDO_INERTIA_MAP @ self.prior[cols])))

    def solve(self, lam, name="inertial_friction", summary=None):
        x = _solve_qp(self.AtA + lam * self.MtM, self.Atb, self.nonnegative, self.lmi)
        x[self.fixed_zero] = 0.0
        n_phi = len(self.prior)
        phi = self.prior + x[:n_phi]
        coefficients, offset = _split_friction(x[n_phi:], self.friction, self.dof)
        return Model(name=name, summary=summary or f"consistent inertial parameters + {self.friction.name} + offsets",
                     phi=phi, friction=self.friction, coefficients=coefficients, offset=offset, regularisation=lam)


def rms_error(model, samples):
    """RMS of measured minus predicted torque per joint [N m]."""
    return np.sqrt(np.mean(np.square(samples.tau - model.predict(samples)), axis=0))
