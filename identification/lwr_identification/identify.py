"""scripts/identify: identifies the arm's dynamics from recordings and judges every model on
data it was not fitted on.

    scripts/identify [--fit A.csv [B.csv ...]] [--check C.csv ...] [--output JSON]
                     [--urdf-output URDF] [--plot-dir DIR] [--hold-out speed|windows:S|none]

The --fit recordings (default: the shared recordings 1 and 2) are split into fitted and held-out
segments (holdout.py); every model is fitted on the fitted segments only, and judged on the
held-out segments and on every sample of the --check recordings. The models:
  rigid_body                 the description's inertias, no friction, no offset (not fitted)
  friction_only              the description's inertias + viscous/Coulomb friction + offsets
  base_parameters_ols        base parameters + friction + offsets, ordinary least squares
  inertial_friction          consistent inertial parameters, regularised toward the description,
                             + viscous/Coulomb friction + offsets (fit.py)
  inertial_friction_stribeck, inertial_friction_asymmetric   the same with one more friction term
  inertial_friction_stribeck_per_joint   the same with the Stribeck term only on the joints where
                             it lowers the joint's error on the data not fitted by more than 2 %
                             (the others' terms kept; or on --stribeck-joints)
  fmu_default                the robot description, friction and offsets the arm FMU ships
                             (resources/identified/, not fitted; when present)
The model the FMU is to ship ("shipped_model") is, among the fitted models whose friction the
FMU computes and which are a robot description, the one with the smallest largest-joint RMS error
on the held-out data; --urdf-output writes it as a URDF.
"""

import argparse
import dataclasses
import datetime
import json
import os
import signal
import sys
import time
from dataclasses import dataclass

import numpy as np

from . import fit as fitting
from . import friction as fr
from . import holdout, paths, plots, robot, urdf
from . import regressor as rg
from .recording import RecordingError, read_recording

REGULARISATION_GRID = tuple(10.0 ** e for e in np.arange(-6.0, 0.01, 0.5))  # lambda [N^2 m^2]
CANDIDATE_FRICTION = (fr.VISCOUS_COULOMB, fr.STRIBECK, fr.ASYMMETRIC)
MIN_SAMPLES = 200  # fitted samples (all joints each) below which a fit of 70+ parameters is refused


@dataclass
class Part:
    """Samples of one recording, one segment of it."""
    file: str
    role: str            # "fitted", "held_out" (of a --fit recording) or "check" (a --check recording)
    samples: fitting.Samples
    recording: object
    mask: np.ndarray


def label(recording, taken):
    name = recording.name()
    return name if name not in taken else recording.path


def load_parts(chain, fit_paths, check_paths, protocol):
    """Reads the recordings, fixes the protocol on the fitted ones, splits and builds the samples."""
    fit_recs = [read_recording(p, joints=chain.dof) for p in fit_paths]
    check_recs = [read_recording(p, joints=chain.dof) for p in check_paths]
    protocol = protocol.fix(fit_recs) if fit_recs else protocol
    parts, names = [], set()
    for role, recs in (("fit", fit_recs), ("check", check_recs)):
        for r in recs:
            name = label(r, names)
            names.add(name)
            Y = rg.regressor(chain, r.q, r.qd, r.qdd)
            full = fitting.Samples(Y=Y, q=r.q, qd=r.qd, tau=r.tau)
            if role == "check":
                parts.append(Part(name, "check", full, r, np.ones(r.samples, dtype=bool)))
                continue
            held = protocol.held_out(r)
            parts.append(Part(name, "fitted", full.rows(~held), r, ~held))
            if held.any():
                parts.append(Part(name, "held_out", full.rows(held), r, held))
    return parts, protocol


def regularisation_curve(samples, speeds, prior_phi, friction, grid=REGULARISATION_GRID):
    """For information: the RMS torque error (all joints) on the fastest third of the fitted
    samples of fits on the slower two thirds, for each lambda of the grid."""
    val = holdout.inner_validation(speeds)
    problem = fitting.ConsistentFit(samples.rows(~val), prior_phi, friction)
    inner = samples.rows(val)
    scores = []
    for lam in grid:
        e = fitting.rms_error(problem.solve(lam), inner)
        scores.append(float(np.sqrt(np.mean(np.square(e)))))
    return {"grid": [float(x) for x in grid], "inner_validation_rms_N_m": scores}


def default_regularisation(samples, friction_only):
    """lambda = the data term the description's rigid body leaves after its friction is fitted,
    (1/N) sum_k sum_j r_kj^2 [N^2 m^2]: changing one body's mass distribution by 100 % costs as
    much as all the misfit of the a-priori model, so the data move a body far only for a clear
    gain. (A lambda chosen by torque errors alone, on part of the fitted data, is far smaller on
    these recordings, and gives bodies of a few grams: the torques do not see the directions of
    the mass matrix the motion does not explore; docs/identification.md.)"""
    r = samples.tau - friction_only.predict(samples)
    return float(np.mean(np.sum(np.square(r), axis=1)))


def fmu_default_model(chain_dof):
    """The model the arm FMU ships by default (resources/identified/: the identified description's
    inertias, the shipped model's friction and sensor offsets), or None when absent."""
    path = paths.identification_json()
    if not (os.path.isfile(path) and os.path.isfile(paths.identified_urdf())):
        return None
    with open(path) as f:
        d = json.load(f)
    shipped = d["models"][d["shipped_model"]]
    c = robot.read_urdf(paths.identified_urdf())
    if c.dof != chain_dof:
        return None
    friction, coefficients = fr.model_from_json(shipped)
    return fitting.Model(name="fmu_default", summary="the arm FMU's default: " + paths.shown_path(paths.identified_urdf())
                         + " with the friction and sensor offsets of the shipped model in " + paths.shown_path(path),
                         phi=rg.chain_parameters(c), friction=friction, coefficients=coefficients,
                         offset=np.array(shipped["offset_N_m"], dtype=float), fitted=False)


PER_JOINT = "inertial_friction_stribeck_per_joint"
# The Stribeck term is kept on a joint where it lowers that joint's RMS error on the data not
# fitted by more than this fraction: a term that does not carry over is left out.
STRIBECK_GAIN = 0.02


def choose_stribeck_joints(chain, fitted, unseen, lam):
    """The joints (0-based) whose Stribeck term carries over: the fit with the term on every
    joint against, for each joint j, the fit with it on every joint but j, both judged on
    joint j's RMS error on the samples not fitted (`unseen`). The joints' fits are coupled
    through the inertial parameters, so each is judged with the others' terms in place."""
    everywhere = fit_stribeck_per_joint(chain, fitted, lam, tuple(range(chain.dof)))
    e_with = fitting.rms_error(everywhere, unseen)
    kept = []
    for j in range(chain.dof):
        others = tuple(i for i in range(chain.dof) if i != j)
        e_without = fitting.rms_error(fit_stribeck_per_joint(chain, fitted, lam, others), unseen)
        if e_with[j] < (1.0 - STRIBECK_GAIN) * e_without[j]:
            kept.append(j)
    return tuple(kept)


def fit_stribeck_per_joint(chain, fitted, lam, joints):
    """The consistent fit with the Stribeck term on `joints` (0-based) only."""
    friction = dataclasses.replace(fr.STRIBECK, stribeck_joints=tuple(joints))
    on = ", ".join(str(j + 1) for j in joints) or "none"
    return fitting.ConsistentFit(fitted, rg.chain_parameters(chain), friction).solve(
        lam, name=PER_JOINT, summary=f"consistent inertial parameters + viscous/Coulomb friction, the Stribeck term "
                                     f"on joints {on} + offsets")


def fit_models(chain, fitted, speed_protocol, regularisation=None, progress=print, stribeck_joints=None):
    """Every fitted model, on the pooled fitted samples (with stribeck_joints, 0-based, also the
    per-joint Stribeck model on them). Returns ({name: Model}, regularisation notes, base
    parameters)."""
    prior = rg.chain_parameters(chain)
    base = rg.base_parameters(chain)
    models = {"rigid_body": fitting.Model(name="rigid_body", summary="the description's rigid body, no friction, no "
                                          "offset", phi=prior, fitted=False)}
    models["friction_only"] = fitting.fit_friction_only(fitted, prior, fr.VISCOUS_COULOMB)
    models["friction_only_stribeck"] = fitting.fit_friction_only(fitted, prior, fr.STRIBECK,
                                                                 name="friction_only_stribeck")
    models["base_parameters_ols"] = fitting.fit_base_ols(fitted, base, fr.VISCOUS_COULOMB)
    lam = regularisation if regularisation is not None else default_regularisation(fitted, models["friction_only"])
    speeds = np.max(np.abs(fitted.qd) / np.asarray(speed_protocol.rate_scale), axis=1)
    notes = {"lambda_N2_m2": lam, "rule": "given on the command line" if regularisation is not None else
             "the data term of friction_only on the fitted samples", "inner_validation": {}}
    for friction in CANDIDATE_FRICTION:
        name = "inertial_friction" if friction is fr.VISCOUS_COULOMB else "inertial_friction_" + friction.name.split("_")[-1]
        started = time.process_time()
        models[name] = fitting.ConsistentFit(fitted, prior, friction).solve(lam, name=name)
        notes["inner_validation"][name] = regularisation_curve(fitted, speeds, prior, friction)
        progress(f"  {name}: fitted with lambda {lam:.3g} N^2 m^2 ({time.process_time() - started:.1f} s with the "
                 "inner-validation curve)")
    if stribeck_joints is not None:
        models[PER_JOINT] = fit_stribeck_per_joint(chain, fitted, lam, stribeck_joints)
    return models, notes, base


def shippable(model):
    return model.fitted and model.phi is not None and model.friction is not None and model.friction.fmu_computes


def unseen_samples(parts):
    """The samples no model is fitted on (held-out segments, --check recordings), or None."""
    unseen = [p.samples for p in parts if p.role in ("held_out", "check")]
    return fitting.Samples.stack(unseen) if unseen else None


def error_tables(models, parts):
    """RMS error per joint: on unseen data per file, on fitted data per file, pooled unseen."""
    unseen, fitted_t = {}, {}
    for p in parts:
        table = unseen if p.role in ("held_out", "check") else fitted_t
        table[p.file] = {name: fitting.rms_error(m, p.samples) for name, m in models.items()}
    pooled = unseen_samples(parts)
    pooled_t = {name: fitting.rms_error(m, pooled) for name, m in models.items()} if pooled else {}
    return unseen, fitted_t, pooled_t, pooled


def errors_by_speed(models, samples, edges):
    """RMS error per joint in bins of that joint's |qd| [rad/s]: {model: (bins, joints)} and counts."""
    out, counts = {}, np.zeros((len(edges) - 1, samples.tau.shape[1]), dtype=int)
    speed = np.abs(samples.qd)
    for name, m in models.items():
        e = samples.tau - m.predict(samples)
        table = np.full((len(edges) - 1, samples.tau.shape[1]), np.nan)
        for b in range(len(edges) - 1):
            inside = (speed >= edges[b]) & (speed < edges[b + 1])
            for j in range(samples.tau.shape[1]):
                if inside[:, j].sum() >= 20:
                    table[b, j] = np.sqrt(np.mean(np.square(e[inside[:, j], j])))
                counts[b, j] = inside[:, j].sum()
        out[name] = table
    return out, counts


def write_result(path, result):
    """The result JSON at `path` (one space of indent, a final newline); a file that cannot be
    written ends the run with its reason."""
    try:
        with open(path, "w") as f:
            json.dump(result, f, indent=1)
            f.write("\n")
    except OSError as e:
        paths.fail(f"{path}: {e.strerror}")
    print(f"wrote {path}")


def rounded(x, digits=6):
    return [None if not np.isfinite(v) else round(float(v), digits) for v in np.ravel(x)]


def model_json(model, chain):
    d = {"summary": model.summary, "fitted": model.fitted}
    if model.regularisation is not None:
        d["regularisation_N2_m2"] = model.regularisation
    if model.friction is not None:
        d["friction_model"] = model.friction.name
        d["friction_terms"] = list(model.friction.terms)
        d["velocity_scale_rad_per_s"] = model.friction.velocity_scale
        if "stribeck" in model.friction.terms:
            d["stribeck_velocity_rad_per_s"] = model.friction.stribeck_velocity
        if model.friction.stribeck_joints is not None:
            d["stribeck_joints"] = [j + 1 for j in model.friction.stribeck_joints]
        for t, term in enumerate(model.friction.terms):
            unit = {"viscous": "N_m_s_per_rad", "coulomb": "N_m", "stribeck": "N_m", "asymmetric": "N_m_s_per_rad"}[term]
            d[f"{term}_{unit}"] = rounded(model.coefficients[:, t])
    if model.offset is not None:
        d["offset_N_m"] = rounded(model.offset)
    if model.phi is not None and model.fitted:
        bodies = {}
        for i, body in enumerate(chain.bodies):
            phi_i = model.phi[10 * i:10 * i + 10]
            c = rg.consistency(phi_i)
            m, com, I = rg.body_from_parameters(phi_i)
            bodies[body.name] = {"mass_kg": round(m, 6), "com_m": rounded(com), "inertia_com_kg_m2":
                                 rounded(I[np.triu_indices(3)], 9),
                                 "pseudo_inertia_min_eigenvalue_kg_m2": float(f"{c.pseudo_inertia_min_eigenvalue:.6g}"),
                                 "triangle_margin_kg_m2": float(f"{c.triangle_margin:.6g}"), "consistent": c.consistent}
        d["bodies"] = bodies
    if model.base_theta is not None:
        d["base_parameters"] = rounded(model.base_theta)
    return d


def print_tables(chain, models, unseen, fitted_t, pooled_t, out=sys.stdout):
    header = f"{'model':<30}" + "".join(f"{'j' + str(j + 1):>7}" for j in range(chain.dof))
    for title, table in (("on data not fitted (held-out segments, --check recordings)", unseen),
                         ("on the fitted segments", fitted_t)):
        for file, rows in table.items():
            print(f"\nRMS torque error [N m], {file}, {title}", file=out)
            print(header, file=out)
            for name, e in rows.items():
                print(f"{name:<30}" + "".join(f"{v:>7.3f}" for v in e), file=out)
    if pooled_t:
        print("\nRMS torque error [N m], all data not fitted", file=out)
        print(header, file=out)
        for name, e in pooled_t.items():
            print(f"{name:<30}" + "".join(f"{v:>7.3f}" for v in e), file=out)


def parse_args(argv):
    p = argparse.ArgumentParser(prog="scripts/identify", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fit", nargs="+", metavar="RECORDING", default=None,
                   help="CSV recordings to fit (t_s, q1..q7, qd1..qd7, qdd1..qdd7, tau1..tau7), split into fitted and "
                        "held-out segments (default: ../shared/data/lwr4plus-real/measurements_1.csv and _2.csv)")
    p.add_argument("--check", nargs="+", metavar="RECORDING", default=[],
                   help="recordings judged on every sample, never fitted")
    p.add_argument("--hold-out", default="speed", metavar="PROTOCOL",
                   help="speed (default), windows:SECONDS or none (see docs/identification.md)")
    p.add_argument("--urdf", default=paths.reference_urdf(), help="the description the fit starts from and is "
                                                                  "regularised toward (default: resources/kuka_lwr4plus.urdf)")
    p.add_argument("--regularisation", type=float, metavar="LAMBDA",
                   help="weight of the pull toward the description [N^2 m^2] (default: the misfit of friction_only, "
                        "see docs/identification.md)")
    p.add_argument("--output", metavar="JSON", help="write the models, the error tables and the provenance here")
    p.add_argument("--urdf-output", metavar="URDF", help="write the shipped model as a robot description here")
    p.add_argument("--stribeck-joints", metavar="J,J...", default=None,
                   help=f"the joints (1-based, comma-separated, or 'none') of {PER_JOINT} (default: those whose "
                        f"error on the data not fitted the term lowers by more than {STRIBECK_GAIN:.0%})")
    p.add_argument("--plot-dir", metavar="DIR", help="write the figures here (needs matplotlib)")
    p.add_argument("--quiet", action="store_true", help="print only the summary")
    args = p.parse_args(argv)
    try:
        args.protocol = holdout.Protocol.parse(args.hold_out)
    except holdout.HoldOutError as e:
        p.error(str(e))
    if args.stribeck_joints is not None:
        text = args.stribeck_joints.strip()
        try:
            joints = [] if text == "none" else [int(j) for j in text.split(",")]
        except ValueError:
            p.error(f"--stribeck-joints takes joint numbers like 2,5 or 'none', not '{text}'")
        if any(j < 1 for j in joints) or len(set(joints)) != len(joints):
            p.error(f"--stribeck-joints: joint numbers start at 1 and appear once, not '{text}'")
        args.stribeck_joints = tuple(sorted(j - 1 for j in joints))
    if args.regularisation is not None and not (args.regularisation >= 0.0 and np.isfinite(args.regularisation)):
        p.error(f"--regularisation must be a number >= 0, not {args.regularisation}")
    if args.fit is None:
        shared = paths.shared_recordings()
        if shared is None and not args.check:
            p.error("no --fit recording given, and ../shared/data/lwr4plus-real is not there")
        # Without any recording to fit, --check judges only what is not fitted (the FMU's default).
        args.fit = shared or []
    if not args.fit and args.urdf_output:
        p.error("--urdf-output needs recordings to fit (--fit)")
    return args


def check_only(args, argv, chain, parts):
    """No recording to fit: the models that need no fit (the reference rigid body, the FMU's
    default) judged on the --check recordings."""
    models = {"rigid_body": fitting.Model(name="rigid_body", summary="the description's rigid body, no friction, no "
                                          "offset", phi=rg.chain_parameters(chain), fitted=False)}
    default = fmu_default_model(chain.dof)
    if default is None:
        paths.fail("nothing to fit and no identified description in resources/identified to check")
    models["fmu_default"] = default
    unseen, _, pooled_t, _ = error_tables(models, parts)
    if not args.quiet:
        print_tables(chain, models, unseen, {}, {})
    print("\nshipped model: fmu_default (checked only: no recording was fitted)")
    result = {"description": "The arm FMU's default model checked on recordings it was not fitted on (scripts/identify "
                             "--check without recordings to fit).",
              "shipped_model": "fmu_default",
              "rms_torque_error_N_m": {f: {n: rounded(e, 4) for n, e in rows.items()} for f, rows in unseen.items()},
              "rms_torque_error_N_m_covers": "every sample of each checked recording",
              "models": {n: model_json(m, chain) for n, m in models.items()},
              "joints": [j.name for j in chain.joints],
              "provenance": provenance(args, argv, parts)}
    if args.output:
        write_result(args.output, result)
    return 0


def provenance(args, argv, parts):
    files = []
    for p in parts:
        if p.role == "held_out":
            continue
        d = paths.describe_file(p.recording.path)
        d.update({"role": "fit" if p.role == "fitted" else "check", "samples": p.recording.samples,
                  "fitted_samples": int(p.mask.sum()) if p.role == "fitted" else 0})
        files.append(d)
    return {"recordings": files, "robot_description": paths.describe_file(args.urdf), "tool": "scripts/identify",
            "command": "scripts/identify " + " ".join(paths.shown_path(a) if os.path.exists(a) else a for a in argv),
            "git_commit": paths.git_commit(), "date": datetime.date.today().isoformat()}


def urdf_header(model, args, prov, pooled_t, protocol, json_path):
    held = pooled_t.get(model.name)
    lines = [
        "KUKA LWR 4+, identified from recordings of the real arm by scripts/identify "
        "(identification/lwr_identification; docs/identification.md).",
        f"Model '{model.name}': {model.summary}.",
        "Inertial parameters: fitted together with the joint friction and the torque sensors' offsets, every link "
        "physically consistent (pseudo-inertia positive definite), regularised toward "
        f"{prov['robot_description']['file']} (lambda = {model.regularisation:.3g} N^2 m^2); what the recordings "
        "cannot identify keeps that description's value."
        if model.regularisation is not None else "Inertial parameters: those of " + prov["robot_description"]["file"] + ".",
        "<dynamics>: viscous damping [N m s/rad] and Coulomb friction [N m] with the arm FMU's tanh regularisation "
        f"at {model.friction.velocity_scale:g} rad/s (the FMU's damping[j], coulomb[j], coulomb_velocity_scale).",
    ]
    if "stribeck" in model.friction.terms:
        lines.append("Stribeck break-away friction above the Coulomb level [N m], decaying as exp(-(qd / "
                     f"{model.friction.stribeck_velocity:g} rad/s)^2), which URDF has no attribute for (the FMU's "
                     "stribeck[j], stribeck_velocity): " + ", ".join(
                         f"{x:.3f}" for x in model.coefficients[:, model.friction.terms.index("stribeck")]) + ".")
    lines += [
        "Sensor offsets (not part of the arm; subtract them from measured torques): "
        + ", ".join(f"{x:.3f}" for x in model.offset) + " N m.",
        "Fitted on: " + "; ".join(f"{f['file']} (sha256 {f['sha256'][:16]}..., {f['fitted_samples']} of {f['samples']} "
                                  "samples)" for f in prov["recordings"] if f["role"] == "fit") + ".",
        f"Hold-out: {protocol.describe()}.",
    ]
    if held is not None:
        lines.append("RMS torque error on the held-out data [N m], joints 1-7: " + " ".join(f"{x:.3f}" for x in held) + ".")
    lines += [f"Written by scripts/identify at commit {prov['git_commit']}, {prov['date']} (the command is in the JSON)."]
    if json_path:
        lines.append(f"Everything else (tables, base parameters, provenance): {paths.shown_path(json_path)}.")
    lines.append("Kinematics, limits and shapes: as " + prov["robot_description"]["file"] + ".")
    out = []
    for text in lines:
        out += urdf.comment_lines(text) + [""]
    return out[:-1]


def main(argv=None):
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)
    argv = sys.argv[1:] if argv is None else argv
    args = parse_args(argv)
    say = (lambda *a, **k: None) if args.quiet else print
    try:
        chain = robot.read_urdf(args.urdf)
        parts, protocol = load_parts(chain, args.fit, args.check, args.protocol)
    except (RecordingError, robot.DescriptionError, holdout.HoldOutError) as e:
        paths.fail(str(e))
    if not args.fit:
        return check_only(args, argv, chain, parts)
    if args.stribeck_joints is not None and any(j >= chain.dof for j in args.stribeck_joints):
        paths.fail(f"--stribeck-joints: the robot has {chain.dof} joints")
    fitted = fitting.Samples.stack([p.samples for p in parts if p.role == "fitted"])
    if fitted.count < MIN_SAMPLES:
        paths.fail(f"only {fitted.count} fitted samples (at least {MIN_SAMPLES} are needed for "
                   f"{10 * chain.dof} inertial parameters and the friction)")
    say(f"hold-out: {protocol.describe()}")
    say(f"fitting on {fitted.count} samples of {', '.join(p.file for p in parts if p.role == 'fitted')}")
    speed_protocol = holdout.Protocol("speed").fix([p.recording for p in parts if p.role == "fitted"])
    try:
        models, regularisation, base = fit_models(chain, fitted, speed_protocol, args.regularisation, progress=say)
    except fitting.FitError as e:
        paths.fail(str(e))
    # The per-joint Stribeck model: on the joints given, or where the term carries over to the
    # data not fitted (none without such data).
    stribeck_joints = args.stribeck_joints
    lam = models["inertial_friction"].regularisation
    unseen = unseen_samples(parts)
    if stribeck_joints is None and unseen is not None:
        stribeck_joints = choose_stribeck_joints(chain, fitted, unseen, lam)
    if stribeck_joints is not None:
        models[PER_JOINT] = fit_stribeck_per_joint(chain, fitted, lam, stribeck_joints)
        on = ", ".join(str(j + 1) for j in stribeck_joints) or "none"
        say(f"  {PER_JOINT}: the Stribeck term on joints {on} "
            f"({'given' if args.stribeck_joints is not None else 'where it lowers the error on the data not fitted'})")
    default = fmu_default_model(chain.dof) if os.path.abspath(args.urdf) == os.path.abspath(paths.reference_urdf()) \
        else None
    if default is not None:
        models["fmu_default"] = default
    unseen, fitted_t, pooled_t, pooled = error_tables(models, parts)
    judged = pooled_t if pooled_t else {n: np.mean([t[n] for t in fitted_t.values()], axis=0) for n in models}
    candidates = [n for n, m in models.items() if shippable(m)]
    shipped = min(candidates, key=lambda n: float(np.max(judged[n])))
    if not args.quiet:
        print_tables(chain, models, unseen, fitted_t, pooled_t)
    print(f"\nshipped model: {shipped} (the smallest largest-joint RMS error on "
          f"{'the data not fitted' if pooled_t else 'the fitted data (nothing held out)'} among {', '.join(candidates)})")
    if pooled_t:
        print("  RMS on the data not fitted [N m]: " + " ".join(f"{x:.3f}" for x in pooled_t[shipped]))

    prov = provenance(args, argv, parts)
    edges = np.array([0.0, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 1.0, 1.5, 2.0, 3.0])
    by_speed, counts = errors_by_speed(models, pooled, edges) if pooled else ({}, None)
    result = {
        "description": "Dynamics of the KUKA LWR 4+ identified from recordings of the real arm (scripts/identify, "
                       "docs/identification.md): every model fitted on the fitted segments only and judged on data it "
                       "was not fitted on.",
        "measurement_model": "tau_measured = Y(q, qd, qdd) phi + friction(qd) + offset; in the arm FMU: the robot "
                             "description holds phi and <dynamics> (damping[j] = viscous, coulomb[j] = coulomb), the "
                             "input tau[j] = tau_measured[j] - offset[j]",
        "shipped_model": shipped,
        "rms_torque_error_N_m": {f: {n: rounded(e, 4) for n, e in rows.items()} for f, rows in unseen.items()},
        "rms_torque_error_N_m_covers": "data no model was fitted on: the held-out segments of each fitted recording, "
                                       "every sample of each checked recording",
        "rms_torque_error_fitted_N_m": {f: {n: rounded(e, 4) for n, e in rows.items()} for f, rows in fitted_t.items()},
        "rms_torque_error_all_not_fitted_N_m": {n: rounded(e, 4) for n, e in pooled_t.items()},
        "rms_torque_error_by_speed_N_m": {"joint_speed_bin_edges_rad_per_s": edges.tolist(),
                                          "samples_per_bin": counts.tolist() if counts is not None else None,
                                          "models": {n: [rounded(row, 4) for row in t] for n, t in by_speed.items()}},
        "hold_out": protocol.to_json(),
        "regularisation": regularisation,
        "base_parameters": {"count": base.count, "names": base.names,
                            "description_values": rounded(base.K @ rg.chain_parameters(chain), 8),
                            "identified_values": {n: rounded(base.K @ m.phi, 8) for n, m in models.items()
                                                  if m.phi is not None and m.fitted and n.startswith("inertial")},
                            "ols_values": rounded(models["base_parameters_ols"].base_theta, 8)},
        "models": {n: model_json(m, chain) for n, m in models.items()},
        "joints": [j.name for j in chain.joints],
        "provenance": prov,
    }
    if args.urdf_output:
        m = models[shipped]
        try:
            urdf.write_identified_urdf(args.urdf, args.urdf_output, chain, m.phi, m.coefficients[:, 0],
                                       m.coefficients[:, 1], urdf_header(m, args, prov, pooled_t, protocol, args.output))
            urdf.check_consistent(robot.read_urdf(args.urdf_output))
        except (OSError, ValueError, robot.DescriptionError) as e:
            paths.fail(f"{args.urdf_output}: {e}")
        result["robot_description"] = paths.shown_path(args.urdf_output)
        print(f"wrote {args.urdf_output}")
    if args.output:
        write_result(args.output, result)
    if args.plot_dir:
        os.makedirs(args.plot_dir, exist_ok=True)
        written = plots.identification_figures(chain, models, parts, shipped, by_speed, counts, edges, args.plot_dir)
        print("wrote " + ", ".join(written))
    return 0


if __name__ == "__main__":
    sys.exit(main())
