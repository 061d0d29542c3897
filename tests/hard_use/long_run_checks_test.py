"""The checks of scripts/long_run on made-up master output: the summary line is read as
lwr-cosim writes it, and each way a run can go wrong fails it (a long run takes an hour; these
take no time). Run by ctest as hard_use.long_run_checks."""
import importlib.machinery
import importlib.util
import os
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "scripts", "long_run")


def load_script():
    loader = importlib.machinery.SourceFileLoader("long_run", SCRIPT)
    spec = importlib.util.spec_from_loader("long_run", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


long_run = load_script()

# What lwr-cosim printed at the end of the hour (seed 1).
HOUR = ("lwr-cosim: warning: at t=252.94987919294962 s the energy residual -0.00042791766794519713 J is above "
        "the tolerance at the minimum step 9.9999999999999995e-08 s; accepted (the summary counts such steps)\n"
        "lwr-cosim: 9414943 steps (328907 rejected), smallest 1e-07 s, largest 0.001 s, largest energy residual "
        "1.28e-03 J (+3.83e+01 J in all); 13 steps above the tolerance at the minimum step\n")
PLAIN = "lwr-cosim: 5188 steps (19 rejected), smallest 2.09e-05 s, largest 0.001 s, largest energy residual 9.96e-06 J (+8.63e-04 J in all)\n"


def result(seconds, rows_per_second=1000, memory_growth=0):
    """A report of read_result() for a run that reached `seconds` with every row."""
    samples = [[float(t), 16 << 20] for t in range(int(seconds) + 1)]
    samples[-1][1] += memory_growth
    return {"rows": int(seconds * rows_per_second) + 1, "last_time": float(seconds), "non_finite_rows": [],
            "times_not_increasing": 0, "memory_samples": samples}


class SummaryLine(unittest.TestCase):
    def test_every_figure_is_read(self):
        s = long_run.parse_summary(HOUR)
        self.assertEqual(s["steps"], 9414943)
        self.assertEqual(s["rejected"], 328907)
        self.assertEqual(s["smallest_step"], 1e-7)
        self.assertEqual(s["largest_step"], 1e-3)
        self.assertEqual(s["largest_energy_residual"], 1.28e-3)
        self.assertEqual(s["energy_residual_in_all"], 38.3)
        self.assertEqual(s["steps_above_tolerance_at_minimum"], 13)

    def test_without_misses_and_without_bonds(self):
        s = long_run.parse_summary(PLAIN)
        self.assertEqual((s["steps"], s["rejected"], s["steps_above_tolerance_at_minimum"]), (5188, 19, 0))
        self.assertEqual(s["energy_residual_in_all"], 8.63e-4)
        s = long_run.parse_summary("lwr-cosim: 100 steps (0 rejected), smallest 0.01 s, largest 0.01 s\n")
        self.assertEqual(s["steps"], 100)
        self.assertIsNone(s["largest_energy_residual"])

    def test_no_summary(self):
        self.assertIsNone(long_run.parse_summary("lwr-cosim: error: the simulation failed: ...\n"))


class Checks(unittest.TestCase):
    def test_the_hour_passes(self):
        c = long_run.check(result(3600), 0, HOUR, 3600000, 3600.0, True)
        self.assertEqual(c["failures"], [])
        self.assertTrue(c["passed"])
        self.assertEqual(c["steps"]["steps_above_tolerance_at_minimum"], 13)
        self.assertIsNone(c["steps_retried_in_halves"])  # adaptive: among the rejected

    def test_a_master_stuck_at_its_minimum_step_fails(self):
        stuck = HOUR.replace("; 13 steps above", "; 3601 steps above")
        c = long_run.check(result(3600), 0, stuck, 3600000, 3600.0, True)
        self.assertFalse(c["passed"])
        self.assertIn("3601 steps did not meet the energy tolerance", " ".join(c["failures"]))

    def test_an_adaptive_run_without_a_summary_fails(self):
        c = long_run.check(result(20), 0, "", 20000, 20.0, True)
        self.assertFalse(c["passed"])
        self.assertIn("no step summary", " ".join(c["failures"]))
        self.assertTrue(long_run.check(result(20), 0, "", 20000, 20.0, False)["passed"])  # fixed steps: none needed

    def test_a_discard_that_could_not_be_recovered_fails(self):
        messages = ("lwr-cosim: 10 steps (40 rejected), smallest 1e-07 s, largest 0.001 s, largest energy residual "
                    "1.00e-06 J (+1.00e-06 J in all)\nlwr-cosim: error: the simulation failed: instance \"arm\" "
                    "discarded the step from t=0.01 s by 1e-07 s, at the minimum step; giving up\n")
        r = result(20)
        r["rows"], r["last_time"] = 11, 0.01
        c = long_run.check(r, 1, messages, 20000, 20.0, True)
        text = " ".join(c["failures"])
        for expected in ("exited with 1", "not at the stop time", "giving up", "lwr-cosim: error"):
            self.assertIn(expected, text)

    def test_non_finite_rows_and_memory_growth_fail(self):
        r = result(20, memory_growth=2 << 20)
        r["non_finite_rows"] = [{"time": "3.5", "variables": ["arm.q[7]"]}]
        c = long_run.check(r, 0, PLAIN, 20000, 20.0, True)
        text = " ".join(c["failures"])
        self.assertIn("non-finite outputs, first at t = 3.5", text)
        self.assertIn("resident memory grew", text)

    def test_fixed_steps_report_their_retries(self):
        messages = "lwr-cosim: 3 step(s) were discarded by an FMU and retried in halves\n"
        self.assertEqual(long_run.check(result(20), 0, messages, 20000, 20.0, False)["steps_retried_in_halves"], 3)


if __name__ == "__main__":
    unittest.main()
