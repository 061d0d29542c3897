#!/usr/bin/python3
"""How the sweep scales on this machine: runs per second on a local Dask cluster of 1, 2, ...
workers, against the same lwr-cosim runs made one after another without Dask, and the
overhead the sweep adds to each run (docs/sweeps.md has the table it printed).

    tests/bench/sweep_scaling.py [--build-dir build] [--workers 1 2 3] [--repeats 3] [--case NAME ...]

Cases: mass_spring (the MassSpringDamper for 10 s at 1 ms: a cheap run, where the overhead
shows), one_step (the same for one step: the sweep's own cost alone) and arm_on_table (the arm
and the ContactWorld for 0.2 s at 0.1 ms). Each sweep is a
fresh output folder; its rate is runs / (time from the cluster being ready to the last
record), so the cluster's start (reported apart) is not in it. The wall overhead per run is
workers / rate - the time of a run made directly; the Dask CPU per run is the CPU time of the
client, scheduler and worker processes (not lwr-cosim's) over a sweep of all runs, less that of
a sweep of one run, per run; of it, the client's and the scheduler's (one process, as a local
cluster runs its scheduler in the client), which a cluster of any size cannot spread out.
Medians of --repeats.
"""

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "sweep"))

from lwr_sweep.engine import run_sweep  # noqa: E402
from lwr_sweep.keep import Keep  # noqa: E402
from lwr_sweep.study import check_study, read_study  # noqa: E402
from lwr_sweep.system import Target  # noqa: E402

CASES = {
    # name: (scenario, parameter, values, lwr-cosim options, final values kept)
    "mass_spring": ("mass_spring.ssd", "msd.x0", ["%.3f" % (0.001 * k) for k in range(1, 101)],
                    ["--stop-time", "10", "--step-size", "1e-3"], ["msd.x"]),
    # One step of 1 ms: as little run as there can be, so what is left is the sweep's own cost.
    "one_step": ("mass_spring.ssd", "msd.x0", ["%.3f" % (0.001 * k) for k in range(1, 201)],
                 ["--stop-time", "1e-3", "--step-size", "1e-3"], ["msd.x"]),
    "arm_on_table": ("arm_on_table.ssd", "arm.payload_mass", ["%.2f" % (0.1 * k) for k in range(20)],
                     ["--stop-time", "0.2"], ["arm.q[*]"]),
}


def alone(lwr_cosim, ssd, parameter, values, options, folder):
    """Wall and CPU seconds of each run made directly, one after another."""
    walls, cpus = [], []
    for k, value in enumerate(values):
        args = [lwr_cosim, "run", ssd, "--output-file", os.path.join(folder, "alone.csv")] + options + \
               ["--start-value", parameter, value]
        started = time.monotonic()
        process = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        _, status, usage = os.wait4(process.pid, 0)
        walls.append(time.monotonic() - started)
        cpus.append(usage.ru_utime + usage.ru_stime)
        if os.waitstatus_to_exitcode(status) != 0:
            raise SystemExit("%s failed" % " ".join(args))
    return walls, cpus


def cpu_seconds():
    """(CPU time of this process: the client and the local cluster's scheduler, which runs in
    it; and of it with every descendant it has waited for: the worker processes once the
    cluster is closed, and through them their lwr-cosim processes)."""
    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    mine = own.ru_utime + own.ru_stime
    return mine, mine + children.ru_utime + children.ru_stime


def swept(target, study, keep, options, lwr_cosim, folder, workers):
    """(run seconds, startup seconds, lwr-cosim wall per run, lwr-cosim CPU per run, CPU of
    everything but lwr-cosim: the client, the scheduler, the workers; CPU of the client and the
    scheduler)."""
    central, before = cpu_seconds()
    output, summary = run_sweep(target, study, keep, options, lwr_cosim, None, folder, workers=workers,
                                log=lambda m: None, stream=open(os.devnull, "w"))
    central_after, after = cpu_seconds()
    spent = after - before
    if summary["ok"] != len(study.runs):
        raise SystemExit("the sweep in %s did not finish every run: %s" % (folder, summary))
    records = list(output.records.values())
    cpus = [r["cpu_time"] for r in records]
    return (summary["run_seconds"], summary["startup_seconds"], [r["wall_time"] for r in records], cpus,
            spent - sum(cpus), central_after - central)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--build-dir", default=os.environ.get("LWR_BUILD_DIR", os.path.join(ROOT, "build")))
    p.add_argument("--workers", type=int, nargs="+", default=[1, 2, 3])
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--case", nargs="+", choices=sorted(CASES), default=sorted(CASES))
    args = p.parse_args()
    lwr_cosim = os.path.join(args.build_dir, "master", "lwr-cosim")
    median = statistics.median
    print("| case | runs | workers | runs/s | vs one at a time | lwr-cosim wall per run [ms] | "
          "lwr-cosim CPU per run [ms] | wall overhead per run [ms] | Dask CPU per run [ms] | "
          "of it client + scheduler [ms] | cluster start [s] |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for name in args.case:
        scenario, parameter, values, options, final = CASES[name]
        ssd = os.path.join(args.build_dir, "scenarios", scenario)
        with tempfile.TemporaryDirectory() as folder:
            study_path = os.path.join(folder, "study.csv")
            with open(study_path, "w") as f:
                f.write(parameter + "\n" + "\n".join(values) + "\n")
            target = Target(ssd)
            study = read_study(study_path)
            check_study(study, target)
            keep = Keep(target.output_names(), final=final)
            rounds = [alone(lwr_cosim, ssd, parameter, values, options, folder) for _ in range(args.repeats)]
            alone_rate = median(len(values) / sum(w) for w, _ in rounds)
            alone_wall = median(median(w) for w, _ in rounds)
            alone_cpu = median(median(c) for _, c in rounds)
            print("| %s | %d | none (one after another) | %.2f | 1 | %.1f | %.1f | | | | |" % (
                name, len(values), alone_rate, 1e3 * alone_wall, 1e3 * alone_cpu))
            for workers in args.workers:
                results = [swept(target, study, keep, options, lwr_cosim, os.path.join(folder, "w%d_%d" % (workers, r)),
                                 workers) for r in range(args.repeats)]
                # The CPU a sweep of one run costs (starting and stopping the cluster), so that
                # what is left of a sweep of all is the CPU per run.
                single = read_study(study_path)
                single.runs = single.runs[:1]
                base = [swept(target, single, keep, options, lwr_cosim, os.path.join(folder, "s%d_%d" % (workers, r)),
                              workers) for r in range(args.repeats)]
                rate = median(len(values) / r[0] for r in results)
                wall = median(median(r[2]) for r in results)
                cpu = median(median(r[3]) for r in results)
                overhead = (workers / rate - 1.0 / alone_rate)
                dask_cpu = (median(r[4] for r in results) - median(b[4] for b in base)) / (len(values) - 1)
                central = (median(r[5] for r in results) - median(b[5] for b in base)) / (len(values) - 1)
                print("| %s | %d | %d | %.2f | %.2f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |" % (
                    name, len(values), workers, rate, rate / alone_rate, 1e3 * wall, 1e3 * cpu, 1e3 * overhead,
                    1e3 * dask_cpu, 1e3 * central, median(r[1] for r in results)), flush=True)

if __name__ == "__main__":
    main()
