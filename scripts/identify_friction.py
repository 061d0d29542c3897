#!/usr/bin/python3
"""Identifies per-joint friction and torque-sensor offsets of the arm from a recording.

    identify_friction.py [options] FIT.csv [CHECK.csv ...]

Model (the arm FMU's, lwr::physics::JointFriction), per joint j and sample k:
    tau_measured = rnea(q, qd, qdd)_j + viscous_j qd_j + coulomb_j tanh(qd_j / s) + offset_j
rnea() is the rigid-body inverse dynamics of the URDF (scripts/lwr_dynamics.py, checked
against lwr::physics::rnea by tests/identification). The friction torque enters with a plus:
the FMU's joints feel tau_actuator - friction, so the torque that moved the measured motion
is the rigid-body torque plus the friction. The offset is the torque sensor's zero error.

With the velocity scale s fixed (the FMU's coulomb_velocity_scale, 0.05 rad/s by default),
the residual is linear in (viscous, coulomb, offset): each joint is one bounded linear least
squares problem (scipy lsq_linear, viscous >= 0, coulomb >= 0, offset free).
--fit-velocity-scale also chooses s, one for all joints as the FMU has one parameter, by
minimising the total squared residual over s.

The parameters are fitted on the first recording; the RMS torque errors are reported on
every recording given: rigid body only (before), with the URDF's <dynamics> friction, and
with the identified friction and offsets (after).
"""

import argparse
import datetime
import hashlib
import json
import os
import signal
import subprocess
import sys
from dataclasses import dataclass

import numpy as np
from scipy.optimize import lsq_linear, minimize_scalar

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lwr_data  # noqa: E402
import lwr_dynamics  # noqa: E402

DEFAULT_VELOCITY_SCALE = 0.05  # [rad/s], the arm FMU's coulomb_velocity_scale default


@dataclass
class FrictionFit:
    """Identified friction per joint, in the FMU's model."""
    viscous: np.ndarray    # [N m s/rad], >= 0
    coulomb: np.ndarray    # [N m], >= 0
    offset: np.ndarray     # torque sensor offset [N m]: measured = joint torque + offset
    velocity_scale: float  # [rad/s], the tanh regularisation of the Coulomb term

    def model_torque(self, qd):
        """The torque the friction and the offset add to the rigid-body torque [N m]."""
        return lwr_dynamics.friction_torque(qd, self.viscous, self.coulomb, self.velocity_scale) + self.offset


def friction_regressor(qd, velocity_scale):
    """Columns of the linear model of one joint: qd, tanh(qd / s), 1 (shape (n, 3))."""
    return np.column_stack([qd, np.tanh(qd / velocity_scale), np.ones_like(qd)])


def fit_friction(qd, residual, velocity_scale):
    """Bounded least squares of residual = viscous qd + coulomb tanh(qd/s) + offset, for every
    joint (qd and residual of shape (n, joints)). Returns a FrictionFit."""
    joints = qd.shape[1]
    x = np.zeros((joints, 3))
    for j in range(joints):
        A = friction_regressor(qd[:, j], velocity_scale)
        # Columns scaled to unit RMS, so the solver's tolerances mean the same on every column.
        scale = lwr_data.rms(A, axis=0)
        scale[scale == 0.0] = 1.0
        sol = lsq_linear(A / scale, residual[:, j], bounds=([0.0, 0.0, -np.inf], [np.inf, np.inf, np.inf]),
                         method="bvls", tol=1e-12)
        if not sol.success:
            raise RuntimeError(f"joint {j + 1}: the least squares fit did not converge: {sol.message}")
        x[j] = sol.x / scale
    return FrictionFit(viscous=np.maximum(x[:, 0], 0.0), coulomb=np.maximum(x[:, 1], 0.0), offset=x[:, 2],
                       velocity_scale=float(velocity_scale))


def fit_velocity_scale(qd, residual, lower=1e-3, upper=1.0):
    """The velocity scale (one for all joints) that minimises the total squared residual of
    fit_friction(), searched on log s in [lower, upper] [rad/s]."""
    def cost(log_s):
        fit = fit_friction(qd, residual, np.exp(log_s))
        return float(np.sum(np.square(residual - fit.model_torque(qd))))
    result = minimize_scalar(cost, bounds=(np.log(lower), np.log(upper)), method="bounded",
                             options={"xatol": 1e-3})
    return fit_friction(qd, residual, float(np.exp(result.x)))


def rigid_body_residual(chain, recording):
    """Measured torque minus the rigid-body inverse dynamics [N m], shape (n, joints)."""
    return recording.tau - lwr_dynamics.rnea(chain, recording.q, recording.qd, recording.qdd)


def urdf_friction(chain, velocity_scale):
    """The URDF's <dynamics damping, friction> as a FrictionFit with no offset."""
    return FrictionFit(viscous=np.array([j.damping for j in chain.joints]),
                       coulomb=np.array([j.friction for j in chain.joints]),
                       offset=np.zeros(chain.dof), velocity_scale=velocity_scale)


def torque_errors(chain, recording, fits):
    """RMS torque error per joint [N m] of the rigid-body model alone ('rigid_body') and with
    each named FrictionFit of `fits` added."""
    residual = rigid_body_residual(chain, recording)
    errors = {"rigid_body": lwr_data.rms(residual)}
    for name, fit in fits.items():
        errors[name] = lwr_data.rms(residual - fit.model_torque(recording.qd))
    return errors


def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 16), b""):
            h.update(block)
    return h.hexdigest()


def git_commit():
    try:
        out = subprocess.run(["git", "-C", lwr_data.project_root(), "rev-parse", "HEAD"], capture_output=True,
                             text=True, timeout=10)
        return out.stdout.strip() if out.returncode == 0 else None
    except OSError:
        return None


def describe_file(path):
    """Name, checksum and, inside the project, the path relative to it (for provenance)."""
    path = os.path.abspath(path)
    root = lwr_data.project_root()
    shown = os.path.relpath(path, root) if path.startswith(root + os.sep) else os.path.basename(path)
    return {"file": shown, "sha256": sha256(path)}


def parameters_json(chain, fit, fit_recording, urdf_path, errors, argv):
    """The fitted parameters with their provenance (resources/identified/lwr4plus_friction.json)."""
    fitted_on = describe_file(fit_recording.path)
    fitted_on.update({"samples": fit_recording.samples, "duration_s": float(fit_recording.t[-1] - fit_recording.t[0])})
    return {
        "description": "Joint friction and torque-sensor offsets of the KUKA LWR 4+, identified from a "
                       "recording of the real arm by bounded linear least squares on the inverse-dynamics "
                       "residual (scripts/identify_friction.py; docs/identification.md).",
        "model": "tau_measured = rnea(q, qd, qdd) + viscous*qd + coulomb*tanh(qd/velocity_scale) + offset; "
                 "in the arm FMU: damping[j] = viscous[j], coulomb[j] = coulomb[j], "
                 "coulomb_velocity_scale = velocity_scale, input tau[j] = tau_measured[j] - offset[j]",
        "joints": [j.name for j in chain.joints],
        "viscous_N_m_s_per_rad": [round(float(x), 6) for x in fit.viscous],
        "coulomb_N_m": [round(float(x), 6) for x in fit.coulomb],
        "offset_N_m": [round(float(x), 6) for x in fit.offset],
        "velocity_scale_rad_per_s": round(fit.velocity_scale, 6),
        "rms_torque_error_N_m": {name: {k: [round(float(x), 4) for x in v] for k, v in e.items()}
                                 for name, e in errors.items()},
        "provenance": {
            "fitted_on": fitted_on,
            "robot_description": describe_file(urdf_path),
            "tool": "scripts/identify_friction.py",
            "command": "scripts/identify_friction.py " + " ".join(
                os.path.relpath(a, lwr_data.project_root()) if os.path.exists(a) else a for a in argv),
            "git_commit": git_commit(),
            "date": datetime.date.today().isoformat(),
        },
    }


def print_report(chain, fits_by_name, errors, out=sys.stdout):
    fit = fits_by_name["identified"]
    print(f"velocity scale {fit.velocity_scale:.4g} rad/s", file=out)
    print(f"{'joint':<16}{'viscous':>10}{'coulomb':>10}{'offset':>10}", file=out)
    print(f"{'':<16}{'N.m.s/rad':>10}{'N.m':>10}{'N.m':>10}", file=out)
    for j, joint in enumerate(chain.joints):
        print(f"{joint.name:<16}{fit.viscous[j]:>10.4f}{fit.coulomb[j]:>10.4f}{fit.offset[j]:>10.4f}", file=out)
    for name, e in errors.items():
        print(f"\nRMS torque error [N.m] on {name}", file=out)
        print(f"{'model':<22}" + "".join(f"{'j' + str(j + 1):>8}" for j in range(chain.dof)), file=out)
        for model, values in e.items():
            print(f"{model:<22}" + "".join(f"{v:>8.3f}" for v in values), file=out)


def plot_torques(chain, recording, fit, path):
    """Measured torques against the rigid-body model and the model with the identified friction."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rigid = lwr_dynamics.rnea(chain, recording.q, recording.qd, recording.qdd)
    full = rigid + fit.model_torque(recording.qd)
    fig, axes = plt.subplots(chain.dof, 1, figsize=(10, 2.0 * chain.dof), sharex=True)
    for j, ax in enumerate(axes):
        ax.plot(recording.t, recording.tau[:, j], color="black", lw=1.2, label="measured")
        ax.plot(recording.t, rigid[:, j], color="tab:orange", lw=0.9, label="rigid body (URDF inertia)")
        ax.plot(recording.t, full[:, j], color="tab:blue", lw=0.9, label="rigid body + identified friction, offset")
        ax.set_ylabel(f"tau{j + 1} [N m]")
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper right", fontsize=8, ncol=3)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(f"Joint torques, {recording.name()}: measured and predicted from measured q, qd, qdd")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_friction_curves(chain, recording, fit, path):
    """The rigid-body residual against the joint rate, with the fitted friction characteristic."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    residual = rigid_body_residual(chain, recording)
    cols = 4
    rows = (chain.dof + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.8 * rows))
    axes = axes.ravel()
    for j in range(chain.dof):
        ax = axes[j]
        ax.plot(recording.qd[:, j], residual[:, j], ".", ms=1.5, color="gray", alpha=0.5)
        v = np.linspace(recording.qd[:, j].min(), recording.qd[:, j].max(), 400)
        ax.plot(v, lwr_dynamics.friction_torque(v, fit.viscous[j], fit.coulomb[j], fit.velocity_scale) + fit.offset[j],
                color="tab:blue", lw=1.5)
        ax.set_title(f"joint {j + 1}", fontsize=9)
        ax.set_xlabel("qd [rad/s]", fontsize=8)
        ax.set_ylabel("tau - rnea [N m]", fontsize=8)
        ax.grid(alpha=0.3)
    for ax in axes[chain.dof:]:
        ax.axis("off")
    fig.suptitle(f"Rigid-body residual against joint rate ({recording.name()}) and the fitted friction + offset")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("recordings", nargs="*", metavar="RECORDING",
                   help="CSV recordings (t_s, q1..q7, qd1..qd7, qdd1..qdd7, tau1..tau7); the first is fitted, "
                        "all are checked. Default: ../shared/data/lwr4plus-real/measurements_1.csv and _2.csv")
    p.add_argument("--urdf", default=lwr_data.default_urdf(), help="robot description (default: resources/kuka_lwr4plus.urdf)")
    p.add_argument("--velocity-scale", type=float, default=DEFAULT_VELOCITY_SCALE,
                   help="tanh regularisation of the Coulomb term [rad/s] (default: the FMU's 0.05)")
    p.add_argument("--fit-velocity-scale", action="store_true", help="also fit the velocity scale (one for all joints)")
    p.add_argument("--output", help="write the parameters with their provenance to this JSON file")
    p.add_argument("--plot-dir", help="write identification_torques.png and identification_friction.png here")
    args = p.parse_args(argv)
    if not (args.velocity_scale > 0.0 and np.isfinite(args.velocity_scale)):
        p.error(f"--velocity-scale must be a positive number, not {args.velocity_scale}")
    if not args.recordings:
        defaults = lwr_data.default_recordings()
        if defaults is None:
            p.error("no recording given, and ../shared/data/lwr4plus-real is not there")
        args.recordings = defaults
    return args


def main(argv=None):
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)
    argv = sys.argv[1:] if argv is None else argv
    args = parse_args(argv)
    try:
        chain = lwr_dynamics.read_urdf(args.urdf)
        recordings = [lwr_data.read_recording(path, joints=chain.dof) for path in args.recordings]
    except (lwr_data.RecordingError, lwr_dynamics.DescriptionError) as e:
        lwr_data.fail(str(e))
    fit_on = recordings[0]
    residual = rigid_body_residual(chain, fit_on)
    if args.fit_velocity_scale:
        fit = fit_velocity_scale(fit_on.qd, residual)
    else:
        fit = fit_friction(fit_on.qd, residual, args.velocity_scale)
    fits = {"urdf_friction": urdf_friction(chain, fit.velocity_scale), "identified": fit}
    errors = {}
    for r in recordings:
        label = r.name() if r.name() not in errors else r.path
        errors[label] = torque_errors(chain, r, fits)
    print(f"fitted on {fit_on.name()} ({fit_on.samples} samples)")
    print_report(chain, fits, errors)
    for r in recordings[1:]:
        refit = fit_friction(r.qd, rigid_body_residual(chain, r), fit.velocity_scale)
        print(f"\nrepeatability: the same fit on {r.name()} gives")
        print("  viscous " + " ".join(f"{x:.3f}" for x in refit.viscous))
        print("  coulomb " + " ".join(f"{x:.3f}" for x in refit.coulomb))
        print("  offset  " + " ".join(f"{x:.3f}" for x in refit.offset))
    if args.output:
        with open(args.output, "w") as f:
            json.dump(parameters_json(chain, fit, fit_on, args.urdf, errors, argv), f, indent=2)
            f.write("\n")
        print(f"\nwrote {args.output}")
    if args.plot_dir:
        os.makedirs(args.plot_dir, exist_ok=True)
        check = recordings[1] if len(recordings) > 1 else recordings[0]
        plot_torques(chain, check, fit, os.path.join(args.plot_dir, "identification_torques.png"))
        plot_friction_curves(chain, fit_on, fit, os.path.join(args.plot_dir, "identification_friction.png"))
        print(f"wrote the figures to {args.plot_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
