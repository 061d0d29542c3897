"""scripts/validate_fmu.py: validates the arm FMU against a recording with open-loop predictions
of the joint angles.

    scripts/validate_fmu.py [options] [RECORDING.csv]

Over windows of the recording (one starting every --spacing seconds), the FMU starts from the
measured state (q, qd at a sample), is fed the measured torques, and runs open loop; its
angles after each horizon (0.1, 0.25, 0.5 s by default) are compared with the measured ones.
Reported per joint and horizon: the median and the 95th percentile of |q_predicted - q_measured|
over the windows, for each configuration:
  reference    resources/kuka_lwr4plus.urdf (box-approximated inertias) with the friction fitted for
               it (scripts/identify's friction_only model, or friction_only_stribeck when the
               shipped model has a Stribeck term, on every joint or on some)
  identified   resources/identified/lwr4plus_identified.urdf with the shipped model's friction
  fmu_default  the FMU's own defaults (nothing set but the start state): the shipped model
and, as a yardstick, 'hold': the prediction that the arm does not move at all. Every
configuration is fed the measured torques minus the sensor offsets of the model it stands for
(scripts/identify's JSON: the offset belongs to the sensor, not to the joint).
--segments held_out keeps the windows that lie wholly in the segments the identification held
out (its JSON's protocol, applied to this recording).

Inputs: the FMU holds its inputs over a communication step (--step, 1 ms); each step gets the
measured torque linearly interpolated at the step's midpoint, which makes the held torque's
integral over the step exact to second order. Measured angles at the horizons are linearly
interpolated between samples (error below 1e-5 rad at 200 Hz for this slow motion).
"""

import argparse
import json
import math
import os
import signal
import sys
import time
from dataclasses import dataclass, field

import numpy as np

from . import fmu as lwr_fmu
from . import friction as fr
from . import holdout, paths, robot
from .recording import RecordingError, read_recording

CONFIGURATIONS = ("reference", "identified", "fmu_default")
DEFAULT_HORIZONS = (0.1, 0.25, 0.5)  # [s]
# The descriptions as the FMU ships them in its resources/ folder (fmu_src/arm/CMakeLists.txt).
FMU_RESOURCE = {"reference": "kuka_lwr4plus.urdf", "identified": "identified/lwr4plus_identified.urdf"}


@dataclass
class Configuration:
    """What the FMU is told besides the start state: parameters, and the torque offset that is
    taken off the measured torques before they are fed to it."""
    name: str
    parameters: dict           # FMU variable name -> value
    offset: np.ndarray         # [N m] per joint
    strings: dict = field(default_factory=dict)  # FMU string parameters (robot_description)


@dataclass
class WindowResult:
    t0: float                  # [s] start of the window (a sample time)
    errors: np.ndarray         # (horizons, joints) |q_predicted - q_measured| [rad]; NaN if it failed
    trajectory_t: np.ndarray   # [s] times of the stored prediction (every 10 ms)
    trajectory_q: np.ndarray   # (times, joints) predicted angles [rad]
    failure: str = ""


@dataclass
class Validation:
    configuration: str
    horizons: tuple
    windows: list = field(default_factory=list)

    def errors(self):
        """(windows, horizons, joints) absolute errors of the windows that ran [rad]."""
        ok = [w.errors for w in self.windows if not w.failure]
        return np.array(ok) if ok else np.zeros((0, len(self.horizons), 0))

    def failures(self):
        return [w for w in self.windows if w.failure]

    def median(self):
        return np.median(self.errors(), axis=0)

    def percentile95(self):
        return np.percentile(self.errors(), 95.0, axis=0)


def model_configuration(name, identification, model_name, robot_description):
    """The FMU told a model of scripts/identify's JSON: its friction as parameters, its sensor
    offsets taken off the measured torques, and (unless None) the robot description."""
    entry = identification["models"][model_name]
    friction, coefficients = fr.model_from_json(entry)
    strings = {"robot_description": robot_description} if robot_description else {}
    return Configuration(name, fr.fmu_parameters(friction, coefficients), np.array(entry["offset_N_m"], dtype=float),
                         strings)


def make_configuration(name, identification):
    """A Configuration by name (see the module's documentation); identification: the JSON
    scripts/identify wrote (models, offsets)."""
    shipped = identification["shipped_model"]
    if name == "reference":
        # The reference inertias with the friction fitted for them (on the same fitted segments).
        reference_friction = shipped.replace("inertial_friction", "friction_only").replace("_per_joint", "")
        if reference_friction not in identification["models"]:
            reference_friction = "friction_only"
        return model_configuration(name, identification, reference_friction, FMU_RESOURCE["reference"])
    if name == "identified":
        return model_configuration(name, identification, shipped, FMU_RESOURCE["identified"])
    if name == "fmu_default":
        entry = identification["models"][shipped]
        return Configuration(name, {}, np.array(entry["offset_N_m"], dtype=float))
    raise ValueError(f"unknown configuration '{name}' (one of {', '.join(CONFIGURATIONS)})")


def configuration_from_json(name, entry):
    """The Configuration a validation JSON (results_json()) recorded under a name."""
    if entry.get("parameters") is None:
        raise ValueError(f"configuration '{name}' was not run through the FMU")
    return Configuration(name, dict(entry["parameters"]), np.array(entry["torque_offset_N_m"], dtype=float),
                         dict(entry.get("strings") or {}))


def window_starts(recording, spacing, longest_horizon, start=None, stop=None, inside=None):
    """Sample indices where windows start: the first sample at or after each multiple of
    `spacing` from `start`, while the window ends inside the recording (and starts before `stop`);
    with `inside` (a mask of the samples), only windows whose samples all lie in it."""
    t = recording.t
    first = t[0] if start is None else max(start, t[0])
    last = t[-1] - longest_horizon
    if stop is not None:
        last = min(last, stop)
    starts = []
    k = 0
    while True:
        wanted = first + k * spacing
        if wanted > last + 1e-12:
            break
        i = int(np.searchsorted(t, wanted - 1e-12))
        if i < len(t) and t[i] <= last + 1e-12 and (not starts or i != starts[-1]):
            end = int(np.searchsorted(t, t[i] + longest_horizon + 1e-12))
            if inside is None or inside[i:min(end + 1, len(t))].all():
                starts.append(i)
        k += 1
    return starts


def interpolate(t, values, times):
    """Linear interpolation of each column of values (samples at t) at the given times."""
    return np.column_stack([np.interp(times, t, values[:, j]) for j in range(values.shape[1])])


def run_window(fmu, recording, i0, configuration, horizons, step, solver, tolerance):
    """One open-loop prediction from sample i0. Returns a WindowResult."""
    joints = recording.joints
    t0 = float(recording.t[i0])
    steps_at = [int(round(h / step)) for h in horizons]
    n_steps = max(steps_at)
    reals = dict(configuration.parameters)
    for j in range(joints):
        reals[f"q[{j + 1}]"] = float(recording.q[i0, j])
        reals[f"qd[{j + 1}]"] = float(recording.qd[i0, j])
    midpoints = t0 + (np.arange(n_steps) + 0.5) * step
    tau = interpolate(recording.t, recording.tau, midpoints) - configuration.offset
    tau_refs = fmu.refs([f"tau[{j + 1}]" for j in range(joints)])
    q_refs = fmu.refs([f"q[{j + 1}]" for j in range(joints)])
    keep_every = max(1, int(round(0.01 / step)))
    traj_t, traj_q = [t0], [recording.q[i0].copy()]
    predicted = {}
    failure = ""
    try:
        fmu.start(t0, reals, {"solver": solver}, tolerance=tolerance, strings=configuration.strings)
        for k in range(n_steps):
            fmu.set_real(tau_refs, tau[k])
            fmu.do_step(t0 + k * step, step)  # t_k from the counter, never accumulated
            if (k + 1) % keep_every == 0 or (k + 1) in steps_at:
                q = np.array(fmu.get_real(q_refs))
                if (k + 1) % keep_every == 0:
                    traj_t.append(t0 + (k + 1) * step)
                    traj_q.append(q)
                predicted[k + 1] = q
    except lwr_fmu.FmuError as e:
        failure = str(e)
    errors = np.full((len(horizons), joints), np.nan)
    if not failure:
        for h_index, n in enumerate(steps_at):
            measured = interpolate(recording.t, recording.q, [t0 + n * step])[0]
            errors[h_index] = np.abs(predicted[n] - measured)
    return WindowResult(t0=t0, errors=errors, trajectory_t=np.array(traj_t), trajectory_q=np.array(traj_q),
                        failure=failure)


def hold_baseline(recording, horizons, starts):
    """The errors of the predictor that does nothing (q stays at its start value), as a
    Validation: what a model that keeps the arm still would score."""
    v = Validation("hold", tuple(horizons))
    for i0 in starts:
        t0 = float(recording.t[i0])
        measured = interpolate(recording.t, recording.q, [t0 + h for h in horizons])
        v.windows.append(WindowResult(t0=t0, errors=np.abs(measured - recording.q[i0]), trajectory_t=np.array([t0]),
                                      trajectory_q=recording.q[i0:i0 + 1]))
    return v


def validate(fmu_path, recording, configurations, horizons=DEFAULT_HORIZONS, spacing=0.25, step=1e-3,
             solver="cvode_bdf", tolerance=1e-6, start=None, stop=None, progress=None, inside=None):
    """Runs every window for every configuration. Returns {name: Validation}."""
    starts = window_starts(recording, spacing, max(horizons), start, stop, inside)
    if not starts:
        raise ValueError(f"{recording.name()}: no window of {max(horizons)} s fits between the given start and stop"
                         + (" in the chosen segments" if inside is not None else ""))
    results = {}
    with lwr_fmu.ArmFmu(fmu_path) as fmu:
        for configuration in configurations:
            v = Validation(configuration.name, tuple(horizons))
            for i0 in starts:
                v.windows.append(run_window(fmu, recording, i0, configuration, horizons, step, solver, tolerance))
                if progress:
                    progress(configuration.name, len(v.windows), len(starts))
            results[configuration.name] = v
    results["hold"] = hold_baseline(recording, horizons, starts)
    return results


def results_json(recording, results, settings, configurations):
    """The statistics, with what each configuration told the FMU (so that the same run can be
    repeated after the URDF's or the FMU's defaults have changed)."""
    out = {"recording": recording.name(), "recording_sha256": paths.sha256(recording.path),
           "settings": settings, "configurations": {}}
    told = {c.name: c for c in configurations}
    for name, v in results.items():
        e = v.errors()
        out["configurations"][name] = {
            "parameters": told[name].parameters if name in told else None,
            "strings": told[name].strings if name in told else None,
            "torque_offset_N_m": told[name].offset.tolist() if name in told else None,
            "windows": len(v.windows),
            "failed_windows": [{"t0_s": w.t0, "reason": w.failure} for w in v.failures()],
            "horizons_s": list(v.horizons),
            "median_abs_error_rad": np.round(v.median(), 6).tolist() if len(e) else None,
            "p95_abs_error_rad": np.round(v.percentile95(), 6).tolist() if len(e) else None,
        }
    return out


def print_report(recording, results, out=sys.stdout):
    for name, v in results.items():
        e = v.errors()
        print(f"\n{name}: {len(v.windows)} windows on {recording.name()}, {len(v.failures())} failed", file=out)
        for w in v.failures()[:3]:
            print(f"  failed at t0 = {w.t0:.3f} s: {w.failure}", file=out)
        if not len(e):
            continue
        joints = e.shape[2]
        print(f"  |q error| [deg], median / 95th percentile", file=out)
        print(f"  {'horizon':<9}" + "".join(f"{'j' + str(j + 1):>10}{'':7}" for j in range(joints)), file=out)
        med, p95 = np.degrees(v.median()), np.degrees(v.percentile95())
        for h_index, h in enumerate(v.horizons):
            print(f"  {h:<7.3g}s " + "".join(f"{med[h_index, j]:>9.3f}/{p95[h_index, j]:<7.3f}" for j in range(joints)),
                  file=out)


def plot_angles(recording, results, path, span=None):
    """Measured angles with the predicted windows overlaid (one colour per configuration)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    colours = {"reference": "tab:orange", "identified": "tab:blue", "fmu_default": "tab:green"}
    joints = recording.joints
    lo, hi = span if span else (recording.t[0], recording.t[-1])
    sel = (recording.t >= lo) & (recording.t <= hi)
    fig, axes = plt.subplots(joints, 1, figsize=(10, 1.9 * joints), sharex=True)
    for j, ax in enumerate(axes):
        ax.plot(recording.t[sel], np.degrees(recording.q[sel, j]), color="black", lw=1.4, label="measured")
        for name, v in results.items():
            if name == "hold":
                continue
            first = True
            for w in v.windows:
                if w.failure or w.t0 < lo or w.t0 > hi:
                    continue
                ax.plot(w.trajectory_t, np.degrees(w.trajectory_q[:, j]), color=colours.get(name, "gray"), lw=0.8,
                        label=f"FMU, {name}" if first else None)
                first = False
        ax.set_ylabel(f"q{j + 1} [deg]")
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper right", fontsize=8, ncol=3)
    axes[-1].set_xlabel("t [s]")
    horizon = max(next(iter(results.values())).horizons)
    fig.suptitle(f"Joint angles, {recording.name()}: measured, and the FMU open loop for {horizon} s\n"
                 f"from the measured state, fed the measured torques")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_errors(recording, results, path):
    """Median and 95th percentile of the angle error against the horizon, per joint."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    colours = {"reference": "tab:orange", "identified": "tab:blue", "fmu_default": "tab:green", "hold": "gray"}
    any_v = next(iter(results.values()))
    joints = recording.joints
    fig, axes = plt.subplots(1, joints, figsize=(2.2 * joints, 3.2), sharey=True)
    for j, ax in enumerate(axes):
        # 'hold' first and thin, so that a configuration with the same errors stays visible on top.
        for name, v in sorted(results.items(), key=lambda item: item[0] != "hold"):
            if not len(v.errors()):
                continue
            h = np.array(v.horizons)
            style = {"color": colours.get(name, "gray"), "lw": 3.0 if name == "hold" else 1.3,
                     "alpha": 0.35 if name == "hold" else 1.0}
            ax.plot(h, np.degrees(v.median()[:, j]), "o-", label=f"{name} median", **style)
            ax.plot(h, np.degrees(v.percentile95()[:, j]), "s--", label=f"{name} 95 %", **style)
        ax.set_yscale("log")
        ax.set_title(f"joint {j + 1}", fontsize=9)
        ax.set_xlabel("horizon [s]", fontsize=8)
        ax.grid(alpha=0.3, which="both")
    axes[0].set_ylabel("|q error| [deg]")
    axes[-1].legend(fontsize=7)
    fig.suptitle(f"Open-loop angle error of the FMU over {len(any_v.windows)} windows of {recording.name()}")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def positive(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number") from None
    if not (value > 0.0 and math.isfinite(value)):
        raise argparse.ArgumentTypeError(f"{text} must be a positive number")
    return value


def parse_args(argv):
    p = argparse.ArgumentParser(prog="scripts/validate_fmu.py", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("recording", nargs="?", help="CSV recording (default: ../shared/data/lwr4plus-real/measurements_2.csv)")
    p.add_argument("--fmu", default=paths.default_fmu(), help="LwrArm.fmu or its unpacked folder (default: build/fmus/LwrArm)")
    p.add_argument("--identification", default=paths.identification_json(),
                   help="scripts/identify's JSON: the models' sensor offsets and the hold-out protocol "
                        "(default: resources/identified/lwr4plus_identification.json)")
    p.add_argument("--configurations", default="reference,identified,fmu_default",
                   help="comma-separated: " + ", ".join(CONFIGURATIONS))
    p.add_argument("--segments", default="all", choices=("all", "held_out", "fitted"),
                   help="windows anywhere (all), or only wholly inside the identification's held-out or fitted "
                        "segments")
    p.add_argument("--horizons", default="0.1,0.25,0.5", help="prediction horizons [s] (default 0.1,0.25,0.5)")
    p.add_argument("--spacing", type=positive, default=0.25, help="time between window starts [s] (default 0.25)")
    p.add_argument("--start", type=float, help="first window start [s]")
    p.add_argument("--stop", type=float, help="last window start [s]")
    p.add_argument("--step", type=positive, default=1e-3, help="communication step [s] (default 1e-3)")
    p.add_argument("--solver", default="cvode_bdf", help="the FMU's solver parameter (default cvode_bdf: Coulomb "
                                                         "friction near zero speed makes the ODE stiff)")
    p.add_argument("--tolerance", type=positive, default=1e-6, help="relative tolerance (default 1e-6)")
    p.add_argument("--output", help="write the statistics to this JSON file")
    p.add_argument("--plot-dir", help="write validation_angles.png and validation_errors.png here")
    p.add_argument("--plot-span", default=None, help="time span of the angle plot, 'T0,T1' [s] (default: all)")
    args = p.parse_args(argv)
    try:
        args.horizons = tuple(positive(x) for x in args.horizons.split(","))
        args.plot_span = tuple(float(x) for x in args.plot_span.split(",")) if args.plot_span else None
    except (argparse.ArgumentTypeError, ValueError) as e:
        p.error(str(e))
    for h in args.horizons:
        if abs(h / args.step - round(h / args.step)) > 1e-9:
            p.error(f"the horizon {h} s is not a multiple of the step {args.step} s")
    args.configurations = [c.strip() for c in args.configurations.split(",") if c.strip()]
    for c in args.configurations:
        if c not in CONFIGURATIONS:
            p.error(f"unknown configuration '{c}' (one of {', '.join(CONFIGURATIONS)})")
    if args.recording is None:
        defaults = paths.shared_recordings()
        if defaults is None:
            p.error("no recording given, and ../shared/data/lwr4plus-real is not there")
        args.recording = defaults[1]
    return args


def load_identification(path):
    try:
        with open(path) as f:
            d = json.load(f)
        d["models"], d["shipped_model"]  # noqa: B018 (the keys every configuration needs)
    except OSError as e:
        raise ValueError(f"{path}: cannot read: {e.strerror} (write it with scripts/identify --output)") from None
    except (json.JSONDecodeError, KeyError, TypeError) as e:
        raise ValueError(f"{path}: not a JSON of scripts/identify ({e})") from None
    return d


def main(argv=None):
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)
    argv = sys.argv[1:] if argv is None else argv
    args = parse_args(argv)
    if not os.path.exists(args.fmu):
        paths.fail(f"{args.fmu}: no such FMU (build it: cmake --build build --target LwrArm_fmu, or pass --fmu)")
    try:
        identification = load_identification(args.identification)
        chain = robot.read_urdf(paths.reference_urdf())
        recording = read_recording(args.recording, joints=chain.dof)
        configurations = [make_configuration(c, identification) for c in args.configurations]
        inside = None
        if args.segments != "all":
            held = holdout.Protocol.from_json(identification["hold_out"]).held_out(recording)
            inside = held if args.segments == "held_out" else ~held
    except (RecordingError, robot.DescriptionError, ValueError, KeyError, OSError) as e:
        paths.fail(str(e))
    started = time.monotonic()

    def progress(name, done, total):
        if sys.stderr.isatty():
            print(f"\r{name}: window {done}/{total}", end="" if done < total else "\n", file=sys.stderr)

    try:
        results = validate(args.fmu, recording, configurations, args.horizons, args.spacing, args.step, args.solver,
                           args.tolerance, args.start, args.stop, progress, inside)
    except (lwr_fmu.FmuError, ValueError, OSError) as e:
        paths.fail(str(e))
    print(f"validated {args.fmu} on {recording.name()} ({args.segments} segments) in "
          f"{time.monotonic() - started:.1f} s (solver {args.solver}, rtol {args.tolerance}, step {args.step} s)")
    print_report(recording, results)
    if args.output:
        with lwr_fmu.ArmFmu(args.fmu) as fmu:
            guid = fmu.md.guid
        settings = {"fmu_guid": guid, "git_commit": paths.git_commit(),
                    "command": "scripts/validate_fmu.py " + " ".join(argv),
                    "solver": args.solver, "relative_tolerance": args.tolerance, "step_s": args.step,
                    "spacing_s": args.spacing, "start_s": args.start, "stop_s": args.stop, "segments": args.segments,
                    "identification": paths.shown_path(args.identification)}
        with open(args.output, "w") as f:
            json.dump(results_json(recording, results, settings, configurations), f, indent=2)
            f.write("\n")
        print(f"\nwrote {args.output}")
    if args.plot_dir:
        os.makedirs(args.plot_dir, exist_ok=True)
        plot_angles(recording, results, os.path.join(args.plot_dir, "validation_angles.png"), args.plot_span)
        plot_errors(recording, results, os.path.join(args.plot_dir, "validation_errors.png"))
        print(f"wrote the figures to {args.plot_dir}")
    failed = sum(len(v.failures()) for v in results.values())
    return 0 if failed == 0 else 3


if __name__ == "__main__":
    sys.exit(main())
