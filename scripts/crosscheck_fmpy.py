#!/usr/bin/python3
"""Cross-checks the project's FMUs and master against FMPy.

    scripts/crosscheck_fmpy.py [--build-dir BUILD] [--output-dir DIR]

For each FMU (MassSpringDamper, LwrArm, ContactWorld) it runs one case twice: with this
project's master (lwr-cosim run-single) and with FMPy's simulate_fmu, same start values, same
input signal, same communication step, and compares every output the two results share. It
also runs FMPy's validate_fmu on each archive. Both drive the same binary, so the results
differ only if the two masters do something different (input interpolation, the order of
set/doStep/get, the time grid): the tolerance is 1e-9 of each output's range (1 where it is
smaller), except where a case says why not.

Exit status: 0 when everything agrees, 1 when something does not (each difference is
printed), 77 when FMPy cannot be imported (ctest reports the test as skipped).
"""
import argparse
import contextlib
import csv
import io
import os
import subprocess
import sys
import tempfile

SKIPPED = 77

try:
    import numpy as np
    import fmpy
    from fmpy import simulate_fmu
    from fmpy.validation import validate_fmu
except ImportError as error:  # FMPy is not installed here: nothing to compare with
    print("crosscheck_fmpy: skipped, FMPy cannot be imported (%s)" % error)
    sys.exit(SKIPPED)

TOLERANCE = 1e-9


def far_away(body):
    """Start values that put a ContactWorld body far from everything in the scene."""
    return {"body[%d].p[1]" % body: 10.0 * body, "body[%d].p[2]" % body: 10.0}


# One case per FMU: start values, an input signal (a list of (name, times, values)), the run.
CASES = [
    {
        # Report 5.1: 1 N on I = C = R = 1 from rest.
        "fmu": "MassSpringDamper",
        "start_values": {"I": 1.0, "C": 1.0, "R": 1.0},
        "inputs": [("F", [0.0, 10.0], [1.0, 1.0])],
        "stop_time": 10.0,
        "step_size": 1e-3,
    },
    {
        # Report 6.1 motion 2 for one second: tau[2] = 100 sin(t), sampled every millisecond
        # (a continuous signal: FMPy adds no event points, so both masters use the same grid).
        # RK4 at fixed steps: the arm's integrator restarts after every fmi2GetFMUstate (so that
        # a rollback repeats the step exactly), which lwr-cosim calls before each step and FMPy
        # never, so an adaptive solver's step sequence, and its result within its tolerance,
        # would differ from the start. With RK4 the two runs are identical up to the first
        # joint-limit contact (0.36 s); there the restart changes the result by 2e-12, which
        # the wall amplifies to 2e-7 by the end: hence this case's tolerance.
        "fmu": "LwrArm",
        "start_values": {"solver": 4, "fixed_step": 5e-5},
        "tolerance": 1e-6,
        "inputs": [("tau[2]", [n * 1e-3 for n in range(1001)], [100.0 * np.sin(n * 1e-3) for n in range(1001)])],
        "stop_time": 1.0,
        "step_size": 1e-3,
    },
    {
        # The default scene (the arm next to the table): link 7's cylinder, upright above the
        # table, pushed 15 mm into its top and sliding sideways; links 1-6 far away.
        "fmu": "ContactWorld",
        "start_values": dict(sum((list(far_away(b).items()) for b in range(1, 7)), []),
                             **{"body[7].p[1]": 0.6, "body[7].v[2]": 0.05}),
        "inputs": [("body[7].p[3]", [0.0, 1.0], [0.35, 0.31]),
                   ("body[7].v[3]", [0.0, 1.0], [-0.04, -0.04]),
                   ("body[7].p[2]", [0.0, 1.0], [0.0, 0.05])],
        "stop_time": 1.0,
        "step_size": 1e-3,
    },
]


def run_master(master, fmu_file, case, work):
    """The master's result for a case, as {name: numpy array}."""
    input_file = os.path.join(work, case["fmu"] + "_input.csv")
    times = case["inputs"][0][1]
    with open(input_file, "w") as f:
        f.write(",".join(['"time"'] + ['"%s"' % name for name, _, _ in case["inputs"]]) + "\n")
        for i, t in enumerate(times):
            f.write(",".join(["%.17g" % t] + ["%.17g" % values[i] for _, _, values in case["inputs"]]) + "\n")
    output_file = os.path.join(work, case["fmu"] + "_lwr-cosim.csv")
    command = [master, "run-single", fmu_file, "--stop-time", repr(case["stop_time"]),
               "--step-size", repr(case["step_size"]), "--input-file", input_file, "--output-file", output_file]
    for name, value in case["start_values"].items():
        command += ["--start-value", name, repr(value)]
    run = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if run.returncode != 0:
        raise RuntimeError("%s failed (%d):\n%s" % (" ".join(command), run.returncode, run.stdout))
    with open(output_file, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    data = np.array([[float(x) for x in row] for row in rows[1:] if row])
    return {name: data[:, i] for i, name in enumerate(header)}


def run_fmpy(fmu_file, case):
    """FMPy's result for a case, as {name: numpy array}."""
    names = [name for name, _, _ in case["inputs"]]
    times = case["inputs"][0][1]
    signal = np.array([tuple([t] + [values[i] for _, _, values in case["inputs"]]) for i, t in enumerate(times)],
                      dtype=[("time", np.float64)] + [(name, np.float64) for name in names])
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):  # a "missing input" warning per unconnected input
        result = simulate_fmu(fmu_file, fmi_type="CoSimulation", stop_time=case["stop_time"],
                              step_size=case["step_size"], output_interval=case["step_size"],
                              start_values=case["start_values"], input=signal)
    unset = printed.getvalue().count("missing input")
    if unset:
        print("%s: FMPy keeps %d inputs without a signal at their start values (so does lwr-cosim)" % (case["fmu"], unset))
    return {name: np.asarray(result[name], dtype=float) for name in result.dtype.names}


def compare(name, master, reference, tolerance):
    """The differences, one line each (empty when they agree)."""
    problems = []
    if len(master["time"]) != len(reference["time"]):
        return ["%s: %d rows from lwr-cosim, %d from FMPy" % (name, len(master["time"]), len(reference["time"]))]
    if np.max(np.abs(master["time"] - reference["time"])) > 1e-12:
        problems.append("%s: the time grids differ" % name)
    shared = [n for n in master if n != "time" and n in reference]
    if not shared:
        return ["%s: no output in common" % name]
    worst = (0.0, "")
    for n in shared:
        scale = max(1.0, float(np.max(np.abs(reference[n]))))
        difference = float(np.max(np.abs(master[n] - reference[n]))) / scale
        if difference > worst[0]:
            worst = (difference, n)
        if difference > tolerance:
            i = int(np.argmax(np.abs(master[n] - reference[n])))
            problems.append("%s: %s differs by %.3g (relative to its range) at t = %g: lwr-cosim %.17g, FMPy %.17g"
                            % (name, n, difference, master["time"][i], master[n][i], reference[n][i]))
    identical_until = next((master["time"][i] for i in range(len(master["time"]))
                            if any(abs(master[n][i] - reference[n][i]) > 1e-12 * max(1.0, abs(reference[n][i])) for n in shared)),
                           None)
    print("%s: %d outputs over %d rows, largest relative difference %.3g (%s), tolerance %g%s"
          % (name, len(shared), len(master["time"]), worst[0], worst[1] or "-", tolerance,
             "" if identical_until is None else ", identical to 1e-12 until t = %g" % identical_until))
    return problems


def main():
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build-dir", default=os.environ.get("LWR_BUILD_DIR", os.path.join(here, "build")))
    parser.add_argument("--output-dir", help="keep the inputs and results here (default: a temporary folder)")
    args = parser.parse_args()
    master = os.path.join(args.build_dir, "master", "lwr-cosim")
    if not os.access(master, os.X_OK):
        print("crosscheck_fmpy: no master at %s (build the lwr-cosim target)" % master)
        return 1
    print("crosscheck_fmpy: FMPy %s from %s" % (fmpy.__version__, os.path.dirname(fmpy.__file__)))

    problems = []
    with tempfile.TemporaryDirectory(prefix="lwr-crosscheck-") as temporary:
        work = args.output_dir or temporary
        os.makedirs(work, exist_ok=True)
        for case in CASES:
            fmu_file = os.path.join(args.build_dir, "fmus", case["fmu"] + ".fmu")
            if not os.path.exists(fmu_file):
                problems.append("%s: %s is not built" % (case["fmu"], fmu_file))
                continue
            found = validate_fmu(fmu_file)
            for problem in found:
                problems.append("%s: FMPy's validate_fmu: %s" % (case["fmu"], problem))
            print("%s: FMPy's validate_fmu found %d problems" % (case["fmu"], len(found)))
            try:
                ours = run_master(master, fmu_file, case, work)
                theirs = run_fmpy(fmu_file, case)
            except Exception as error:  # a failed run is a finding, not a crash of the check
                problems.append("%s: %s" % (case["fmu"], error))
                continue
            problems += compare(case["fmu"], ours, theirs, case.get("tolerance", TOLERANCE))
    for problem in problems:
        print("DIFFERENCE " + problem)
    print("crosscheck_fmpy: %s" % ("agrees" if not problems else "%d differences" % len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
