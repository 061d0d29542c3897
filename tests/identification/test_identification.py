#!/usr/bin/python3
"""Tests of the friction identification and of the FMU validation (scripts/).

    test_identification.py CASE [--rnea-tool PATH] [--fmu DIR] [--shared DIR] [--python PATH]

runs one TestCase of this file (ctest runs each as its own test). Exit status 77 when every
test of the case was skipped (what it needs is absent), which ctest reports as Skipped.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCRIPTS = os.path.join(ROOT, "scripts")
sys.path.insert(0, SCRIPTS)
import identify_friction  # noqa: E402
import lwr_data  # noqa: E402
import lwr_dynamics  # noqa: E402
import validate_fmu  # noqa: E402

URDF = os.path.join(ROOT, "resources", "kuka_lwr4plus.urdf")
IDENTIFIED = os.path.join(ROOT, "resources", "identified", "lwr4plus_friction.json")
VALIDATION = os.path.join(ROOT, "resources", "identified", "lwr4plus_fmu_validation.json")

# Filled from the command line in main().
OPTIONS = argparse.Namespace(rnea_tool="", fmu="", shared="", python=sys.executable)


def recordings_dir():
    return os.path.join(OPTIONS.shared, "data", "lwr4plus-real") if OPTIONS.shared else ""


def require_recordings(test):
    d = recordings_dir()
    if not d or not os.path.isfile(os.path.join(d, "measurements_2.csv")):
        test.skipTest(f"the real LWR 4+ recordings are not there ({d or 'no --shared'}/measurements_*.csv; "
                      "they live in ../shared next to the clone)")
    return [os.path.join(d, f"measurements_{i}.csv") for i in (1, 2)]


def require_fmu(test):
    if not OPTIONS.fmu or not os.path.isfile(os.path.join(OPTIONS.fmu, "modelDescription.xml")):
        test.skipTest(f"the arm FMU is not built ({OPTIONS.fmu or 'no --fmu'}); build the LwrArm_fmu target")
    return OPTIONS.fmu


def tool_rnea(urdf, q, qd, qdd):
    """lwr::physics::rnea through the lwr-rnea tool."""
    text = "\n".join(",".join(repr(float(x)) for x in row) for row in np.hstack([q, qd, qdd])) + "\n"
    out = subprocess.run([OPTIONS.rnea_tool, urdf], input=text, capture_output=True, text=True, timeout=60)
    if out.returncode != 0:
        raise AssertionError(f"lwr-rnea failed ({out.returncode}): {out.stderr}")
    return np.array([[float(x) for x in line.split(",")] for line in out.stdout.split()])


# A tool and a 2 kg point-like payload fixed to the flange through two fixed joints: both
# implementations must fold them into link 7 the same way.
TOOL_LINKS = """
  <joint name="flange_joint" type="fixed">
    <origin xyz="0 0 0.05" rpy="0.3 -0.2 0.1"/>
    <parent link="lwr_7_link"/>
    <child link="tool_link"/>
  </joint>
  <link name="tool_link">
    <inertial>
      <origin xyz="0.01 0.02 0.04" rpy="0.5 0 0.2"/>
      <mass value="0.8"/>
      <inertia ixx="0.003" ixy="0.0001" ixz="0" iyy="0.0025" iyz="-0.0002" izz="0.002"/>
    </inertial>
  </link>
  <joint name="tip_joint" type="fixed">
    <origin xyz="0 0.03 0.1" rpy="0 0 0"/>
    <parent link="tool_link"/>
    <child link="tip_link"/>
  </joint>
  <link name="tip_link">
    <inertial>
      <mass value="1.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
</robot>"""


class RneaMatchesPhysics(unittest.TestCase):
    """The scripts' numpy inverse dynamics is lwr::physics::rnea."""

    def setUp(self):
        if not OPTIONS.rnea_tool or not os.path.isfile(OPTIONS.rnea_tool):
            self.skipTest("no lwr-rnea tool (--rnea-tool)")
        self.rng = np.random.default_rng(7)

    def random_states(self, n):
        return (self.rng.uniform(-3, 3, (n, 7)), self.rng.uniform(-3, 3, (n, 7)), self.rng.uniform(-10, 10, (n, 7)))

    def test_random_states_of_the_arm(self):
        q, qd, qdd = self.random_states(200)
        expected = tool_rnea(URDF, q, qd, qdd)
        got = lwr_dynamics.rnea(lwr_dynamics.read_urdf(URDF), q, qd, qdd)
        self.assertEqual(got.shape, expected.shape)
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-9)
        self.assertGreater(np.abs(expected).max(), 10.0)  # not a comparison of zeros

    def test_fixed_links_folded_into_the_last_body(self):
        with open(URDF) as f:
            text = f.read()
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "with_tool.urdf")
            with open(path, "w") as f:
                f.write(text.replace("</robot>", TOOL_LINKS))
            q, qd, qdd = self.random_states(100)
            expected = tool_rnea(path, q, qd, qdd)
            chain = lwr_dynamics.read_urdf(path)
            np.testing.assert_allclose(lwr_dynamics.rnea(chain, q, qd, qdd), expected, rtol=0, atol=1e-9)
            # ... and the tool changes the torques, so the fold is really exercised.
            bare = tool_rnea(URDF, q, qd, qdd)
            self.assertGreater(np.abs(expected - bare).max(), 1.0)
            self.assertAlmostEqual(chain.bodies[-1].mass, 0.25 + 0.8 + 1.2, places=12)

    def test_gravity_alone_at_the_real_recording(self):
        paths = require_recordings(self)
        r = lwr_data.read_recording(paths[0])
        rows = slice(0, None, 25)
        expected = tool_rnea(URDF, r.q[rows], r.qd[rows], r.qdd[rows])
        got = lwr_dynamics.rnea(lwr_dynamics.read_urdf(URDF), r.q[rows], r.qd[rows], r.qdd[rows])
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-9)


class RecordingReader(unittest.TestCase):
    """Recordings are read by column name; bad files give an error naming the place."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)

    def write(self, name, text):
        path = os.path.join(self.tmp.name, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def good_table(self, n=5):
        rng = np.random.default_rng(3)
        t = np.arange(n) * 0.005
        return t, rng.normal(size=(n, 7)), rng.normal(size=(n, 7)), rng.normal(size=(n, 7)), rng.normal(size=(n, 7))

    def test_round_trip(self):
        t, q, qd, qdd, tau = self.good_table()
        path = os.path.join(self.tmp.name, "r.csv")
        lwr_data.write_recording(path, t, q, qd, qdd, tau)
        r = lwr_data.read_recording(path)
        for a, b in ((r.t, t), (r.q, q), (r.qd, qd), (r.qdd, qdd), (r.tau, tau)):
            np.testing.assert_array_equal(a, b)

    def test_columns_found_by_name_in_any_order(self):
        t, q, qd, qdd, tau = self.good_table()
        path = os.path.join(self.tmp.name, "r.csv")
        lwr_data.write_recording(path, t, q, qd, qdd, tau)
        with open(path) as f:
            rows = [line.rstrip("\n").split(",") for line in f]
        order = list(reversed(range(len(rows[0]))))
        shuffled = self.write("shuffled.csv", "\n".join(",".join(row[i] for i in order) for row in rows) + "\n")
        r = lwr_data.read_recording(shuffled)
        np.testing.assert_array_equal(r.tau, tau)
        np.testing.assert_array_equal(r.t, t)

    def assert_refused(self, path, *fragments):
        with self.assertRaises(lwr_data.RecordingError) as caught:
            lwr_data.read_recording(path)
        for fragment in fragments:
            self.assertIn(fragment, str(caught.exception))

    def test_bad_files_are_refused_with_the_place(self):
        t, q, qd, qdd, tau = self.good_table()
        path = os.path.join(self.tmp.name, "good.csv")
        lwr_data.write_recording(path, t, q, qd, qdd, tau)
        with open(path) as f:
            lines = f.read().splitlines()
        header, body = lines[0], lines[1:]
        self.assert_refused(self.write("missing.csv", header.replace("tau7_Nm", "torque7") + "\n" + "\n".join(body)),
                            "no column 'tau7'")
        bad = body[:]
        bad[2] = bad[2].replace(bad[2].split(",")[5], "abc", 1)
        self.assert_refused(self.write("text.csv", header + "\n" + "\n".join(bad)), "row 4", "'abc' is not a number")
        bad = body[:]
        bad[1] = bad[1].replace(bad[1].split(",")[3], "nan", 1)
        self.assert_refused(self.write("nan.csv", header + "\n" + "\n".join(bad)), "row 3", "not finite")
        bad = body[:]
        bad[3] = body[2]
        self.assert_refused(self.write("time.csv", header + "\n" + "\n".join(bad)), "time does not increase at row 5")
        bad = body[:]
        bad[0] = ",".join(bad[0].split(",")[:-1])
        self.assert_refused(self.write("ragged.csv", header + "\n" + "\n".join(bad)), "row 2 has 28 fields")
        self.assert_refused(self.write("empty.csv", ""), "empty file")
        self.assert_refused(os.path.join(self.tmp.name, "absent.csv"), "absent.csv", "cannot read")


class RobotDescription(unittest.TestCase):
    """The scripts' URDF reader refuses what it cannot use, naming the element."""

    def assert_refused(self, body, *fragments):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "bad.urdf")
            with open(path, "w") as f:
                f.write(body)
            with self.assertRaises(lwr_dynamics.DescriptionError) as caught:
                lwr_dynamics.read_urdf(path)
        for fragment in (path,) + fragments:
            self.assertIn(fragment, str(caught.exception))

    def test_bad_descriptions(self):
        link_b = '<link name="b"><inertial><mass value="{m}"/><inertia ixx="1" iyy="1" izz="1"/></inertial></link>'
        joint = '<joint name="j" type="{t}"><parent link="a"/><child link="{c}"/>{extra}</joint>'

        def robot(m="1", t="revolute", c="b", extra=""):
            return f'<robot name="r"><link name="a"/>{link_b.format(m=m)}{joint.format(t=t, c=c, extra=extra)}</robot>'
        self.assert_refused("not xml", "syntax error")
        self.assert_refused(robot(m="x"), '<link name="b"> <inertial> <mass>', 'value="x" is not a number')
        self.assert_refused(robot(m="0"), '<link name="b">', "positive mass")
        self.assert_refused(robot(c="c"), '<joint name="j">', 'no <link name="c">')
        self.assert_refused(robot(t="prismatic"), "type 'prismatic' is not supported")
        self.assert_refused(robot(extra='<axis xyz="0 0 0"/>'), "a zero axis")
        self.assert_refused(robot(extra='<axis xyz="0 1"/>'), "is not 3 finite numbers")
        self.assert_refused(robot(extra='<dynamics damping="-1"/>'), "negative damping")
        self.assert_refused(robot(extra='<origin xyz="0 0 nan"/>'), "<origin xyz>")
        # ... and the same robot without the faults is read.
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "good.urdf")
            with open(path, "w") as f:
                f.write(robot(extra='<dynamics damping="0.5" friction="0.2"/>'))
            chain = lwr_dynamics.read_urdf(path)
        self.assertEqual(chain.dof, 1)
        self.assertEqual((chain.joints[0].damping, chain.joints[0].friction), (0.5, 0.2))


class FrictionFit(unittest.TestCase):
    """The bounded linear fit on residuals made by the friction model itself."""

    def test_recovers_known_parameters_from_noisy_residuals(self):
        rng = np.random.default_rng(11)
        n, s = 4000, 0.05
        t = np.linspace(0, 20, n)
        qd = np.column_stack([0.8 * np.sin(2 * np.pi * (0.1 + 0.03 * j) * t + j) for j in range(7)])
        viscous = np.array([1.5, 0.0, 0.3, 0.0, 0.7, 0.2, 0.05])
        coulomb = np.array([0.4, 0.6, 0.0, 0.25, 0.8, 0.1, 0.03])
        offset = np.array([0.8, -0.7, 0.1, 0.0, -0.3, 0.5, -0.1])
        noise = 0.05  # [N m]
        residual = lwr_dynamics.friction_torque(qd, viscous, coulomb, s) + offset + rng.normal(0, noise, (n, 7))
        fit = identify_friction.fit_friction(qd, residual, s)
        # 4000 samples with 0.05 N m noise: standard errors are below 0.005; 0.02 is 4 or more of them.
        np.testing.assert_allclose(fit.viscous, viscous, atol=0.02)
        np.testing.assert_allclose(fit.coulomb, coulomb, atol=0.02)
        np.testing.assert_allclose(fit.offset, offset, atol=0.02)
        self.assertTrue(np.all(fit.viscous >= 0.0) and np.all(fit.coulomb >= 0.0))
        after = lwr_data.rms(residual - fit.model_torque(qd))
        np.testing.assert_allclose(after, noise, rtol=0.1)

    def test_bounds_hold_where_the_unbounded_fit_goes_negative(self):
        # A residual that looks like negative damping and negative Coulomb friction (what a
        # model error correlated with qd can look like): no negative friction comes out.
        rng = np.random.default_rng(5)
        qd = rng.uniform(-1, 1, (2000, 2))
        residual = np.column_stack([-0.5 * qd[:, 0] + 0.2, -0.1 * np.tanh(qd[:, 1] / 0.05) + 0.6 * qd[:, 1]])
        unbounded = [np.linalg.lstsq(identify_friction.friction_regressor(qd[:, j], 0.05), residual[:, j], rcond=None)[0]
                     for j in range(2)]
        self.assertLess(unbounded[0][0], -0.1)
        self.assertLess(unbounded[1][1], -0.05)
        fit = identify_friction.fit_friction(qd, residual, 0.05)
        self.assertEqual(fit.viscous[0], 0.0)
        self.assertEqual(fit.coulomb[1], 0.0)
        self.assertTrue(np.all(fit.viscous >= 0.0) and np.all(fit.coulomb >= 0.0))
        self.assertGreater(fit.viscous[1], 0.1)  # the positive part of joint 2 is still fitted

    def test_velocity_scale_is_found(self):
        rng = np.random.default_rng(2)
        qd = rng.uniform(-0.8, 0.8, (3000, 3))
        residual = lwr_dynamics.friction_torque(qd, [0.2, 0.5, 0.1], [0.5, 0.3, 0.8], 0.02) + rng.normal(0, 0.01, (3000, 3))
        fit = identify_friction.fit_velocity_scale(qd, residual)
        self.assertAlmostEqual(fit.velocity_scale, 0.02, delta=0.002)
        np.testing.assert_allclose(fit.coulomb, [0.5, 0.3, 0.8], atol=0.02)


def reference_motion(t):
    """A smooth excitation like the recorded one (two harmonics per joint, |qd| < 0.8 rad/s),
    inside the joint limits. Returns q, qd, qdd, each (len(t), 7)."""
    t = np.asarray(t)[:, None]
    q0 = np.array([0.0, 0.4, 0.0, -0.9, 0.0, 0.6, 0.0])
    a = np.array([[0.5, 0.3, 0.6, 0.4, 0.6, 0.5, 0.7], [0.15, 0.1, 0.2, 0.15, 0.3, 0.2, 0.3]])
    w = 2 * np.pi * np.array([[0.13, 0.11, 0.17, 0.12, 0.19, 0.15, 0.14], [0.37, 0.29, 0.41, 0.33, 0.45, 0.39, 0.31]])
    phase = np.arange(7) * 0.9
    q = q0 + a[0] * np.sin(w[0] * t + phase) + a[1] * np.sin(w[1] * t + 2 * phase)
    qd = a[0] * w[0] * np.cos(w[0] * t + phase) + a[1] * w[1] * np.cos(w[1] * t + 2 * phase)
    qdd = -a[0] * w[0] ** 2 * np.sin(w[0] * t + phase) - a[1] * w[1] ** 2 * np.sin(w[1] * t + 2 * phase)
    return q, qd, qdd


def synthesize(fmu_path, viscous, coulomb, offset, velocity_scale, duration=12.0, step=1e-3, every=5, seed=1):
    """A recording the arm FMU itself makes: the FMU, with the given friction, is driven along
    reference_motion() by the feed-forward torque (rigid body and friction at the reference)
    plus a PD loop (gains scaled by the mass matrix, 5 Hz) that keeps the open-loop
    unstable arm on the reference. Sampled every `every` steps:
    q, qd from the FMU, qdd by central differences of qd over one step, and tau the torque
    that acted around the sample (the mean of the two held steps) plus the sensor offset.
    Returns (t, q, qd, qdd, tau) without noise."""
    import lwr_fmu
    chain = lwr_dynamics.read_urdf(URDF)
    n = int(round(duration / step))
    t_mid = (np.arange(n) + 0.5) * step
    q_ref, qd_ref, qdd_ref = reference_motion(t_mid)
    feed_forward = lwr_dynamics.rnea(chain, q_ref, qd_ref, qdd_ref) + \
        lwr_dynamics.friction_torque(qd_ref, viscous, coulomb, velocity_scale)
    # The loop's gains are M(q_ref) omega^2 and M(q_ref) 2 omega: each joint's error decays at
    # the same 5 Hz whatever the configuration (M column by column: rnea with qdd = e_j, no
    # gravity, minus the velocity terms).
    zero = np.zeros_like(q_ref)
    bias = lwr_dynamics.rnea(chain, q_ref, zero, zero, gravity=np.zeros(3))
    mass = np.empty((n, 7, 7))
    for j in range(7):
        unit = np.zeros_like(q_ref)
        unit[:, j] = 1.0
        mass[:, :, j] = lwr_dynamics.rnea(chain, q_ref, zero, unit, gravity=np.zeros(3)) - bias
    omega = 2 * np.pi * 5.0
    q0, qd0, _ = reference_motion([0.0])
    reals = validate_fmu.friction_parameters(viscous, coulomb, velocity_scale)
    for j in range(7):
        reals[f"q[{j + 1}]"], reals[f"qd[{j + 1}]"] = float(q0[0, j]), float(qd0[0, j])
    x = np.zeros((n + 1, 14))
    u = np.zeros((n, 7))
    with lwr_fmu.ArmFmu(fmu_path, "synthesis") as fmu:
        fmu.start(0.0, reals, {"solver": "arkode_erk", "limits_enabled": 0}, tolerance=1e-8)
        tau_refs = fmu.refs([f"tau[{j + 1}]" for j in range(7)])
        x_refs = fmu.refs([f"q[{j + 1}]" for j in range(7)] + [f"qd[{j + 1}]" for j in range(7)])
        x[0] = fmu.get_real(x_refs)
        for k in range(n):
            u[k] = feed_forward[k] + mass[k] @ (omega ** 2 * (q_ref[k] - x[k, :7]) + 2 * omega * (qd_ref[k] - x[k, 7:]))
            fmu.set_real(tau_refs, u[k])
            fmu.do_step(k * step, step)
            x[k + 1] = fmu.get_real(x_refs)
    samples = np.arange(every, n, every)
    t = samples * step
    q, qd = x[samples, :7], x[samples, 7:]
    qdd = (x[samples + 1, 7:] - x[samples - 1, 7:]) / (2 * step)
    tau = 0.5 * (u[samples - 1] + u[samples]) + offset
    return t, q, qd, qdd, tau, q_ref


class SyntheticIdentification(unittest.TestCase):
    """The identification recovers the friction of data the arm FMU itself made, with noise."""

    def test_recovers_friction_from_the_fmu(self):
        fmu = require_fmu(self)
        viscous = np.array([1.2, 0.0, 0.4, 0.2, 0.0, 0.3, 0.1])
        coulomb = np.array([0.5, 0.8, 0.0, 0.4, 0.6, 0.1, 0.05])
        offset = np.array([0.8, 0.7, -0.1, -0.3, -0.7, 0.5, -0.1])
        scale = 0.05
        t, q, qd, qdd, tau, q_ref = synthesize(fmu, viscous, coulomb, offset, scale)
        # The loop kept the FMU near the reference, so the data is the excitation it should be.
        ref = q_ref[np.round(t / 1e-3).astype(int) - 1]
        self.assertLess(np.abs(q - ref).max(), 0.01)
        self.assertGreater(np.abs(qd).max(), 0.5)
        chain = lwr_dynamics.read_urdf(URDF)

        # Without noise the fit is exact up to the one-step differences: this is what ties the
        # FMU's friction (sign, tanh, scale) to the fitted model.
        clean = lwr_data.Recording(path="synthetic.csv", t=t, q=q, qd=qd, qdd=qdd, tau=tau)
        fit = identify_friction.fit_friction(qd, identify_friction.rigid_body_residual(chain, clean), scale)
        np.testing.assert_allclose(fit.viscous, viscous, atol=1e-3)
        np.testing.assert_allclose(fit.coulomb, coulomb, atol=1e-3)
        np.testing.assert_allclose(fit.offset, offset, atol=1e-3)

        # Noise of the size the real recording's filtered signals leave.
        rng = np.random.default_rng(4)
        noisy = lwr_data.Recording(path="synthetic.csv", t=t, q=q + rng.normal(0, 1e-4, q.shape),
                                   qd=qd + rng.normal(0, 1e-3, qd.shape), qdd=qdd + rng.normal(0, 0.02, qdd.shape),
                                   tau=tau + rng.normal(0, 0.05, tau.shape))
        residual = identify_friction.rigid_body_residual(chain, noisy)
        fit = identify_friction.fit_friction(noisy.qd, residual, scale)
        # Tolerances: with this noise (0.05 N m on tau, 0.02 rad/s^2 on qdd, 2400 samples) the
        # standard errors are up to 0.019 N m s/rad (viscous of joint 2, whose heavy link turns
        # the qdd noise into torque), 0.004 N m (Coulomb) and 0.0015 N m (offset); over 30 noise
        # seeds the largest errors were 0.037, 0.007 and 0.003.
        np.testing.assert_allclose(fit.viscous, viscous, atol=0.05)
        np.testing.assert_allclose(fit.coulomb, coulomb, atol=0.02)
        np.testing.assert_allclose(fit.offset, offset, atol=0.01)
        before = lwr_data.rms(residual)
        after = lwr_data.rms(residual - fit.model_torque(noisy.qd))
        self.assertTrue(np.all(after < 0.1), f"RMS after the fit {after}")
        self.assertTrue(np.all(before > 2 * after), f"RMS before {before}, after {after}")

    def test_the_command_line_tool_on_a_synthetic_file(self):
        fmu = require_fmu(self)
        viscous = np.array([0.6, 0.3, 0.2, 0.1, 0.2, 0.1, 0.05])
        coulomb = np.array([0.3, 0.5, 0.4, 0.3, 0.2, 0.1, 0.05])
        offset = np.zeros(7)
        t, q, qd, qdd, tau, _ = synthesize(fmu, viscous, coulomb, offset, 0.05, duration=6.0)
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "synthetic.csv")
            lwr_data.write_recording(path, t, q, qd, qdd, tau)
            out_json = os.path.join(tmp, "fit.json")
            run = subprocess.run([OPTIONS.python, os.path.join(SCRIPTS, "identify_friction.py"), path, "--output", out_json],
                                 capture_output=True, text=True, timeout=120)
            self.assertEqual(run.returncode, 0, run.stderr)
            self.assertIn("RMS torque error", run.stdout)
            with open(out_json) as f:
                d = json.load(f)
        np.testing.assert_allclose(d["viscous_N_m_s_per_rad"], viscous, atol=0.02)
        np.testing.assert_allclose(d["coulomb_N_m"], coulomb, atol=0.02)
        self.assertEqual(d["provenance"]["fitted_on"]["samples"], len(t))


class RealRecordings(unittest.TestCase):
    """The checked-in parameters are what the tool fits on recording 1, and they help on 2."""

    def test_checked_in_parameters_are_reproduced(self):
        paths = require_recordings(self)
        with open(IDENTIFIED) as f:
            stored = json.load(f)
        chain = lwr_dynamics.read_urdf(URDF)
        r1 = lwr_data.read_recording(paths[0])
        self.assertEqual(stored["provenance"]["fitted_on"]["sha256"], identify_friction.sha256(paths[0]))
        fit = identify_friction.fit_friction(r1.qd, identify_friction.rigid_body_residual(chain, r1),
                                             stored["velocity_scale_rad_per_s"])
        np.testing.assert_allclose(fit.viscous, stored["viscous_N_m_s_per_rad"], atol=1e-5)
        np.testing.assert_allclose(fit.coulomb, stored["coulomb_N_m"], atol=1e-5)
        np.testing.assert_allclose(fit.offset, stored["offset_N_m"], atol=1e-5)

    def test_identified_friction_reduces_the_error_on_the_other_recording(self):
        paths = require_recordings(self)
        with open(IDENTIFIED) as f:
            stored = json.load(f)
        fit = identify_friction.FrictionFit(np.array(stored["viscous_N_m_s_per_rad"]), np.array(stored["coulomb_N_m"]),
                                            np.array(stored["offset_N_m"]), stored["velocity_scale_rad_per_s"])
        chain = lwr_dynamics.read_urdf(URDF)
        r2 = lwr_data.read_recording(paths[1])
        e = identify_friction.torque_errors(chain, r2, {"identified": fit})
        self.assertTrue(np.all(e["identified"] < e["rigid_body"]), e)
        np.testing.assert_allclose(e["identified"], stored["rms_torque_error_N_m"]["measurements_2.csv"]["identified"],
                                   atol=1e-3)
        np.testing.assert_allclose(e["rigid_body"], stored["rms_torque_error_N_m"]["measurements_2.csv"]["rigid_body"],
                                   atol=1e-3)


class ValidationShortWindow(unittest.TestCase):
    """The FMU on a short stretch of recording 2 stays within the errors reported for all of it."""

    def test_errors_below_the_reported_figures(self):
        paths = require_recordings(self)
        fmu = require_fmu(self)
        with open(VALIDATION) as f:
            reported = json.load(f)
        r2 = lwr_data.read_recording(paths[1])
        horizons = tuple(reported["configurations"]["identified"]["horizons_s"])
        settings = reported["settings"]
        # What the reported run told the FMU, not what the URDF says now: its <dynamics> may since
        # have become the identified values.
        configurations = [validate_fmu.configuration_from_json(name, reported["configurations"][name])
                          for name in ("identified", "urdf")]
        results = validate_fmu.validate(fmu, r2, configurations, horizons, spacing=settings["spacing_s"],
                                        step=settings["step_s"], solver=settings["solver"],
                                        tolerance=settings["relative_tolerance"], start=8.0, stop=10.0)
        for name in ("identified", "urdf"):
            v = results[name]
            self.assertEqual(len(v.failures()), 0, [w.failure for w in v.failures()])
            self.assertGreaterEqual(len(v.windows), 8)
            p95 = np.array(reported["configurations"][name]["p95_abs_error_rad"])
            median = v.median()
            self.assertTrue(np.all(median <= p95), f"{name}: median of the short stretch\n{median}\nabove the reported "
                                                   f"95th percentile\n{p95}")
        # The identified friction predicts the big joints better than the source URDF's 10 N m
        # Coulomb friction, which holds the arm still (its errors are those of 'hold').
        ident, urdf = results["identified"].median(), results["urdf"].median()
        self.assertTrue(np.all(ident[0, :4] < urdf[0, :4]), f"0.1 s medians: identified {ident[0]}, urdf {urdf[0]}")


class CommandLine(unittest.TestCase):
    """Bad input gives a message and a non-zero status, never a traceback."""

    def run_script(self, script, *args):
        return subprocess.run([OPTIONS.python, os.path.join(SCRIPTS, script), *args], capture_output=True, text=True,
                              timeout=60)

    def test_identify_refuses_bad_input(self):
        run = self.run_script("identify_friction.py", "/nonexistent/recording.csv")
        self.assertEqual(run.returncode, 1)
        self.assertIn("/nonexistent/recording.csv: cannot read", run.stderr)
        self.assertNotIn("Traceback", run.stderr)
        run = self.run_script("identify_friction.py", "--velocity-scale", "-1", "x.csv")
        self.assertEqual(run.returncode, 2)
        self.assertIn("--velocity-scale must be a positive number", run.stderr)
        with tempfile.TemporaryDirectory() as tmp:
            bad = os.path.join(tmp, "bad.urdf")
            with open(bad, "w") as f:
                f.write("<robot><link name='a'/><link name='b'/></robot>")
            t = np.arange(3) * 0.01
            z = np.zeros((3, 7))
            rec = os.path.join(tmp, "r.csv")
            lwr_data.write_recording(rec, t, z, z, z, z)
            run = self.run_script("identify_friction.py", "--urdf", bad, rec)
            self.assertEqual(run.returncode, 1)
            self.assertIn("2 root links", run.stderr)

    def test_validate_refuses_bad_input(self):
        run = self.run_script("validate_fmu.py", "--fmu", "/nonexistent/LwrArm", "x.csv")
        self.assertEqual(run.returncode, 1)
        self.assertIn("/nonexistent/LwrArm: no such FMU", run.stderr)
        run = self.run_script("validate_fmu.py", "--horizons", "0.1,0.0005", "--step", "0.001", "x.csv")
        self.assertEqual(run.returncode, 2)
        self.assertIn("not a multiple of the step", run.stderr)
        run = self.run_script("validate_fmu.py", "--configurations", "urdf,wrong", "x.csv")
        self.assertEqual(run.returncode, 2)
        self.assertIn("unknown configuration 'wrong'", run.stderr)

    def test_validate_refuses_a_recording_too_short_for_the_horizon(self):
        fmu = require_fmu(self)
        with tempfile.TemporaryDirectory() as tmp:
            t = np.arange(20) * 0.005
            z = np.zeros((20, 7))
            rec = os.path.join(tmp, "short.csv")
            lwr_data.write_recording(rec, t, z, z, z, z)
            run = self.run_script("validate_fmu.py", "--fmu", fmu, rec)
        self.assertEqual(run.returncode, 1)
        self.assertIn("no window of 0.5 s fits", run.stderr)
        self.assertNotIn("Traceback", run.stderr)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("case", help="a TestCase of this file")
    p.add_argument("--rnea-tool", default="")
    p.add_argument("--fmu", default="")
    p.add_argument("--shared", default="")
    p.add_argument("--python", default=sys.executable)
    args = p.parse_args()
    OPTIONS.__dict__.update(vars(args))
    suite = unittest.defaultTestLoader.loadTestsFromName(args.case, sys.modules[__name__])
    result = unittest.TextTestRunner(verbosity=2).run(suite)
    if not result.wasSuccessful():
        return 1
    if result.testsRun > 0 and len(result.skipped) == result.testsRun:
        return 77
    return 0


if __name__ == "__main__":
    sys.exit(main())
