"""The identification's figures (matplotlib, imported only when figures are asked for)."""

import os

import numpy as np

COLOURS = {"rigid_body": "tab:orange", "friction_only": "tab:green", "base_parameters_ols": "tab:purple",
           "inertial_friction": "tab:blue", "inertial_friction_stribeck": "tab:cyan",
           "inertial_friction_asymmetric": "tab:olive", "fmu_default": "black"}


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def residual_against_speed(chain, by_speed, counts, edges, shown, path, title):
    """RMS torque error per joint in bins of the joint's |qd|, one line per model."""
    plt = _pyplot()
    centres = 0.5 * (edges[:-1] + edges[1:])
    cols = 4
    rows = (chain.dof + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.4 * cols, 2.9 * rows))
    axes = axes.ravel()
    for j in range(chain.dof):
        ax = axes[j]
        for name in shown:
            table = by_speed[name]
            ok = np.isfinite(table[:, j])
            # (fmu_default dashed and on top: it is the shipped model, whose line it covers.)
            ax.plot(centres[ok], table[ok, j], "o--" if name == "fmu_default" else "o-", ms=3,
                    lw=1.0 if name in ("rigid_body", "fmu_default") else 1.4, color=COLOURS.get(name, "gray"),
                    label=name, zorder=3 if name == "fmu_default" else 2)
        ax.axhline(0.4, color="red", lw=0.8, ls=":")
        ax.set_title(f"joint {j + 1}", fontsize=9)
        ax.set_xlabel("|qd| [rad/s]", fontsize=8)
        ax.set_ylabel("RMS error [N m]", fontsize=8)
        ax.set_ylim(bottom=0.0)
        ax.grid(alpha=0.3)
    for ax in axes[chain.dof:]:
        ax.axis("off")
    axes[chain.dof - 1].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.05, 1.0))
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def torques(chain, part_list, models, shown, path):
    """Measured and predicted torques of one recording, its held-out segments shaded."""
    plt = _pyplot()
    recording = part_list[0].recording
    from .fit import Samples
    from . import regressor as rg
    full = Samples(Y=rg.regressor(chain, recording.q, recording.qd, recording.qdd), q=recording.q, qd=recording.qd,
                   tau=recording.tau)
    held = np.zeros(recording.samples, dtype=bool)
    for p in part_list:
        if p.role == "held_out":
            held |= p.mask
    fig, axes = plt.subplots(chain.dof, 1, figsize=(11, 1.9 * chain.dof), sharex=True)
    for j, ax in enumerate(axes):
        ax.fill_between(recording.t, 0, 1, where=held, transform=ax.get_xaxis_transform(), color="0.9", lw=0)
        ax.plot(recording.t, recording.tau[:, j], color="black", lw=1.3, label="measured")
        for name in shown:
            ax.plot(recording.t, models[name].predict(full)[:, j], color=COLOURS.get(name, "gray"), lw=0.9, label=name)
        ax.set_ylabel(f"tau{j + 1} [N m]", fontsize=8)
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper right", fontsize=7, ncol=len(shown) + 1)
    axes[-1].set_xlabel("t [s]  (grey: held out, never fitted)")
    fig.suptitle(f"Joint torques of {part_list[0].file}: measured and predicted from the measured q, qd, qdd",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def friction_curves(chain, parts, model, path):
    """What the shipped model leaves to friction (measured - rigid body - offset) against qd,
    fitted and held-out samples apart, with the identified friction curve."""
    plt = _pyplot()
    cols = 4
    rows = (chain.dof + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.4 * cols, 2.9 * rows))
    axes = axes.ravel()
    vmax = np.zeros(chain.dof)
    for p in parts:
        r = p.samples.tau - model.rigid_body(p.samples) - model.offset
        colour = {"fitted": "0.55", "held_out": "tab:blue", "check": "tab:red"}[p.role]
        for j in range(chain.dof):
            axes[j].plot(p.samples.qd[:, j], r[:, j], ".", ms=1.0, color=colour, alpha=0.4)
        vmax = np.maximum(vmax, np.abs(p.samples.qd).max(axis=0))
    for j in range(chain.dof):
        v = np.linspace(-vmax[j], vmax[j], 400)
        qd = np.zeros((len(v), chain.dof))
        qd[:, j] = v
        axes[j].plot(v, model.friction_torque(qd)[:, j], color="black", lw=1.5)
        axes[j].set_title(f"joint {j + 1}", fontsize=9)
        axes[j].set_xlabel("qd [rad/s]", fontsize=8)
        axes[j].set_ylabel("tau - rigid body - offset [N m]", fontsize=7)
        axes[j].grid(alpha=0.3)
    for ax in axes[chain.dof:]:
        ax.axis("off")
    fig.suptitle(f"Friction seen by '{model.name}' (grey: fitted samples, blue: held out, red: checked) and the "
                 "identified friction (black)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def identification_figures(chain, models, parts, shipped, by_speed, counts, edges, directory):
    written = []
    before_after = [n for n in ("rigid_body", "friction_only", shipped, "fmu_default") if n in models]
    before_after = list(dict.fromkeys(before_after))
    if by_speed:
        path = os.path.join(directory, "identification_residual_speed.png")
        residual_against_speed(chain, by_speed, counts, edges, before_after, path,
                               "RMS torque error against joint speed on the data not fitted: before (rigid body, "
                               "friction only) and after (shipped)")
        written.append(path)
        path = os.path.join(directory, "identification_residual_speed_all.png")
        residual_against_speed(chain, by_speed, counts, edges, list(models), path,
                               "RMS torque error against joint speed on the data not fitted, every model")
        written.append(path)
    first = parts[0].file
    path = os.path.join(directory, "identification_torques.png")
    torques(chain, [p for p in parts if p.file == first], models,
            [n for n in ("rigid_body", shipped) if n in models], path)
    written.append(path)
    path = os.path.join(directory, "identification_friction.png")
    friction_curves(chain, parts, models[shipped], path)
    written.append(path)
    return written
