"""Joint friction models, each linear in its coefficients once its velocity scales are fixed.

The arm FMU's joint friction (lwr::physics::JointFriction) is
    tau_friction(qd) = viscous qd + (coulomb + stribeck exp(-(qd / v_s)^2)) tanh(qd / s)
taken from the joint (the FMU's dynamics is M qdd + h = tau - tau_friction), so the torque that
drove a measured motion is rnea(q, qd, qdd) + tau_friction(qd). s is the FMU's
coulomb_velocity_scale and v_s its stribeck_velocity, one each for all joints. The candidates
the identification compares:
    viscous_coulomb:             viscous qd + coulomb tanh(qd / s)
    viscous_coulomb_stribeck:    + stribeck tanh(qd / s) exp(-(qd / v_s)^2)  (higher at break-away)
    viscous_coulomb_asymmetric:  + asymmetric |qd|  (viscous different by direction; the FMU has
                                 no such term, so it is compared but cannot be shipped)
Every coefficient but the asymmetric one is >= 0, so that friction always dissipates.
"""

from dataclasses import dataclass

import numpy as np

DEFAULT_VELOCITY_SCALE = 0.05   # [rad/s], the arm FMU's coulomb_velocity_scale default
DEFAULT_STRIBECK_VELOCITY = 0.1  # [rad/s]


@dataclass(frozen=True)
class FrictionModel:
    """A friction model: its terms (per joint, a coefficient each) and their velocity scales."""
    name: str
    terms: tuple                         # of "viscous", "coulomb", "stribeck", "asymmetric"
    velocity_scale: float = DEFAULT_VELOCITY_SCALE
    stribeck_velocity: float = DEFAULT_STRIBECK_VELOCITY
    fmu_computes: bool = True            # whether the arm FMU has every term
    # The joints (0-based) the Stribeck term acts on; None: every joint. On the others its
    # coefficient is held at zero (fixed_zero()).
    stribeck_joints: tuple = None

    def columns(self, qd):
        """The regressor columns of each joint's own friction: shape (n, joints, terms)."""
        qd = np.asarray(qd, dtype=float)
        c = []
        for term in self.terms:
            if term == "viscous":
                c.append(qd)
            elif term == "coulomb":
                c.append(np.tanh(qd / self.velocity_scale))
            elif term == "stribeck":
                column = np.tanh(qd / self.velocity_scale) * np.exp(-np.square(qd / self.stribeck_velocity))
                c.append(column * self.stribeck_mask(qd.shape[-1]))
            elif term == "asymmetric":
                c.append(np.abs(qd))
            else:
                raise ValueError(f"unknown friction term '{term}'")
        return np.stack(c, axis=-1)

    def stribeck_mask(self, joints):
        """1 on the joints the Stribeck term acts on, 0 elsewhere."""
        mask = np.ones(joints)
        if self.stribeck_joints is not None:
            mask[:] = 0.0
            mask[list(self.stribeck_joints)] = 1.0
        return mask

    def fixed_zero(self, joints):
        """(joint, term index) of the coefficients held at zero."""
        if "stribeck" not in self.terms or self.stribeck_joints is None:
            return []
        t = self.terms.index("stribeck")
        return [(j, t) for j in range(joints) if j not in self.stribeck_joints]

    def nonnegative(self):
        """Which terms' coefficients must be >= 0."""
        return [term != "asymmetric" for term in self.terms]

    def torque(self, qd, coefficients):
        """tau_friction [N m] for coefficients of shape (joints, terms)."""
        return np.einsum("njt,jt->nj", self.columns(qd), np.asarray(coefficients, dtype=float))


VISCOUS_COULOMB = FrictionModel("viscous_coulomb", ("viscous", "coulomb"))
STRIBECK = FrictionModel("viscous_coulomb_stribeck", ("viscous", "coulomb", "stribeck"))
ASYMMETRIC = FrictionModel("viscous_coulomb_asymmetric", ("viscous", "coulomb", "asymmetric"), fmu_computes=False)
MODELS = {m.name: m for m in (VISCOUS_COULOMB, STRIBECK, ASYMMETRIC)}
FMU_MODELS = tuple(m.name for m in MODELS.values() if m.fmu_computes)


def fmu_parameters(model, coefficients):
    """The arm FMU's friction parameters for a model the FMU computes (coefficients: (joints, terms))."""
    if not model.fmu_computes:
        raise ValueError(f"the arm FMU does not compute the friction model '{model.name}'")
    coefficients = np.asarray(coefficients, dtype=float)
    names = {"viscous": "damping", "coulomb": "coulomb", "stribeck": "stribeck"}
    p = {}
    for term in ("viscous", "coulomb", "stribeck"):
        values = coefficients[:, model.terms.index(term)] if term in model.terms else np.zeros(coefficients.shape[0])
        p.update({f"{names[term]}[{j + 1}]": float(v) for j, v in enumerate(values)})
    p["coulomb_velocity_scale"] = float(model.velocity_scale)
    p["stribeck_velocity"] = float(model.stribeck_velocity)
    return p


def model_from_json(entry):
    """The FrictionModel and coefficients (joints, terms) of a model in scripts/identify's JSON."""
    terms = tuple(entry["friction_terms"])
    joints = entry.get("stribeck_joints")
    model = FrictionModel(entry["friction_model"], terms, velocity_scale=float(entry["velocity_scale_rad_per_s"]),
                          stribeck_velocity=float(entry.get("stribeck_velocity_rad_per_s", DEFAULT_STRIBECK_VELOCITY)),
                          fmu_computes=entry["friction_model"] in FMU_MODELS,
                          stribeck_joints=None if joints is None else tuple(j - 1 for j in joints))
    units = {"viscous": "N_m_s_per_rad", "coulomb": "N_m", "stribeck": "N_m", "asymmetric": "N_m_s_per_rad"}
    coefficients = np.column_stack([entry[f"{t}_{units[t]}"] for t in terms])
    return model, coefficients
