#!/usr/bin/python3
"""Tests of the identification (identification/lwr_identification, scripts/identify) and of the
FMU validation (scripts/validate_fmu.py).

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
sys.path.insert(0, os.path.join(ROOT, "identification"))
from lwr_identification import fit as fitting  # noqa: E402
from lwr_identification import friction as fr  # noqa: E402
from lwr_identification import holdout, identify, open_loop, paths, urdf  # noqa: E402
from lwr_identification import recording as lwr_data  # noqa: E402
from lwr_identification import regressor as rg  # noqa: E402
from lwr_identification import robot as lwr_dynamics  # noqa: E402

URDF = os.path.join(ROOT, "resources", "kuka_lwr4plus.urdf")
IDENTIFIED_URDF = os.path.join(ROOT, "resources", "identified", "lwr4plus_identified.urdf")
IDENTIFICATION = os.path.join(ROOT, "resources", "identified", "lwr4plus_identification.json")
REFERENCE_FRICTION = os.path.join(ROOT, "resources", "identified", "lwr4plus_friction.json")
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

    def test_regressor_times_parameters_is_rnea(self):
        # Y(q, qd, qdd) phi against lwr::physics::rnea, for the reference description, the
        # identified one, and the arm with a tool folded onto its flange.
        q, qd, qdd = self.random_states(200)
        with open(URDF) as f:
            text = f.read()
        with tempfile.TemporaryDirectory() as tmp:
            tool = os.path.join(tmp, "with_tool.urdf")
            with open(tool, "w") as f:
                f.write(text.replace("</robot>", TOOL_LINKS))
            for path in (URDF, IDENTIFIED_URDF, tool):
                chain = lwr_dynamics.read_urdf(path)
                expected = tool_rnea(path, q, qd, qdd)
                got = rg.regressor(chain, q, qd, qdd) @ rg.chain_parameters(chain)
                np.testing.assert_allclose(got, expected, rtol=0, atol=1e-9, err_msg=path)
                self.assertGreater(np.abs(expected).max(), 10.0)
        # Gravity enters through the regressor too (a different gravity vector, no motion).
        chain = lwr_dynamics.read_urdf(URDF)
        zero = np.zeros_like(q)
        g = np.array([1.0, -2.0, -9.0])
        np.testing.assert_allclose(rg.regressor(chain, q, zero, zero, gravity=g) @ rg.chain_parameters(chain),
                                   lwr_dynamics.rnea(chain, q, zero, zero, gravity=g), rtol=0, atol=1e-12)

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


class IdentifiedDescription(unittest.TestCase):
    """What the URDF writer writes is what was fitted, and physically consistent."""

    def test_round_trip_and_consistency(self):
        chain = lwr_dynamics.read_urdf(URDF)
        prior = rg.chain_parameters(chain)
        rng = np.random.default_rng(3)
        # Another consistent set: each body's mass scaled, its CoM shifted by a few cm.
        phi = prior.copy()
        for i in range(chain.dof):
            m, c, I = rg.body_from_parameters(prior[10 * i:10 * i + 10])
            k = rng.uniform(0.7, 1.3)
            phi[10 * i:10 * i + 10] = rg.body_parameters(k * m, c + rng.uniform(-0.02, 0.02, 3), k * I)
        viscous, coulomb = rng.uniform(0, 1, 7), rng.uniform(0, 1, 7)
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "written.urdf")
            urdf.write_identified_urdf(URDF, path, chain, phi, viscous, coulomb, ["a header", "-- with dashes --"])
            back = lwr_dynamics.read_urdf(path)
            np.testing.assert_allclose(rg.chain_parameters(back), phi, rtol=1e-10, atol=1e-13)
            np.testing.assert_allclose([j.damping for j in back.joints], viscous, rtol=1e-11)
            np.testing.assert_allclose([j.friction for j in back.joints], coulomb, rtol=1e-11)
            # Kinematics untouched: the same joint placements.
            for a, b in zip(back.joints, chain.joints):
                np.testing.assert_array_equal(a.p_parent_joint, b.p_parent_joint)
            # lwr::physics reads it (it refuses inconsistent inertias) and agrees on the torques.
            if OPTIONS.rnea_tool and os.path.isfile(OPTIONS.rnea_tool):
                q, qd, qdd = rng.uniform(-2, 2, (20, 7)), rng.uniform(-2, 2, (20, 7)), rng.uniform(-5, 5, (20, 7))
                np.testing.assert_allclose(rg.regressor(back, q, qd, qdd) @ phi, tool_rnea(path, q, qd, qdd), atol=1e-9)
            with open(path) as f:
                text = f.read()
            self.assertTrue(text.startswith('<?xml version="1.0"?>\n<!--\n  a header'))
            self.assertNotIn("-- with", text.split("-->")[0][4:])  # no '--' inside the comment

    def test_consistency_checks(self):
        chain = lwr_dynamics.read_urdf(URDF)
        phi = rg.chain_parameters(chain)[:10]
        self.assertTrue(rg.consistency(phi).consistent)
        m, c, I = rg.body_from_parameters(phi)
        # Principal moments that break the triangle inequality: I_zz > I_xx + I_yy.
        flat = rg.body_parameters(m, c, np.diag([0.001, 0.001, 0.01]))
        self.assertFalse(rg.consistency(flat).consistent)
        self.assertLess(rg.consistency(flat).triangle_margin, 0.0)
        self.assertLess(rg.consistency(flat).pseudo_inertia_min_eigenvalue, 0.0)
        negative = phi.copy()
        negative[0] = -1.0
        self.assertFalse(rg.consistency(negative).consistent)
        # J is linear in phi and has the mass in its corner and the first moments beside it.
        J = rg.pseudo_inertia(phi)
        self.assertEqual(J[3, 3], phi[0])
        np.testing.assert_allclose(J[:3, 3], phi[1:4])
        np.testing.assert_allclose(np.trace(J[:3, :3]), 0.5 * (phi[4] + phi[7] + phi[9]))


class BaseParameters(unittest.TestCase):
    """The base parameters: what the torques see of the inertial parameters."""

    def test_base_regressor_reproduces_the_full_one(self):
        chain = lwr_dynamics.read_urdf(URDF)
        base = rg.base_parameters(chain)
        self.assertEqual(base.count, 43)  # of 70 for this 7-joint arm with a vertical first axis
        rng = np.random.default_rng(9)
        q, qd, qdd = rng.uniform(-3, 3, (300, 7)), rng.uniform(-3, 3, (300, 7)), rng.uniform(-10, 10, (300, 7))
        Y = rg.regressor(chain, q, qd, qdd)
        for _ in range(3):
            phi = rng.normal(size=70)
            np.testing.assert_allclose(base.regressor(Y) @ (base.K @ phi), Y @ phi, rtol=0, atol=1e-9)
        # ... and a change of phi in the null space of K does not move any torque.
        _, _, Vt = np.linalg.svd(base.K)
        null = Vt[base.count:]
        self.assertEqual(null.shape[0], 70 - 43)
        self.assertLess(np.abs(Y @ null.T).max(), 1e-9)


def reference_motion(t):
    """A smooth excitation richer than the recorded one (three harmonics per joint, each joint
    its own frequencies, |qd| < 1.2 rad/s), inside the joint limits. Returns q, qd, qdd."""
    t = np.asarray(t)[:, None]
    q0 = np.array([0.0, 0.4, 0.0, -0.9, 0.0, 0.6, 0.0])
    a = np.array([[0.5, 0.3, 0.6, 0.4, 0.6, 0.5, 0.7], [0.15, 0.1, 0.2, 0.15, 0.3, 0.2, 0.3],
                  [0.05, 0.08, 0.1, 0.1, 0.15, 0.15, 0.2]])
    w = 2 * np.pi * np.array([[0.13, 0.11, 0.17, 0.12, 0.19, 0.15, 0.14], [0.37, 0.29, 0.41, 0.33, 0.45, 0.39, 0.31],
                              [0.71, 0.83, 0.67, 0.77, 0.91, 0.59, 0.97]])
    phase = np.arange(7) * 0.9
    q = q0 + sum(a[h] * np.sin(w[h] * t + (h + 1) * phase) for h in range(3))
    qd = sum(a[h] * w[h] * np.cos(w[h] * t + (h + 1) * phase) for h in range(3))
    qdd = sum(-a[h] * w[h] ** 2 * np.sin(w[h] * t + (h + 1) * phase) for h in range(3))
    return q, qd, qdd


def mass_matrices(chain, q):
    """M(q) column by column: rnea with qdd = e_j, no gravity, minus the velocity terms."""
    zero = np.zeros_like(q)
    bias = lwr_dynamics.rnea(chain, q, zero, zero, gravity=np.zeros(3))
    mass = np.empty((len(q), chain.dof, chain.dof))
    for j in range(chain.dof):
        unit = np.zeros_like(q)
        unit[:, j] = 1.0
        mass[:, :, j] = lwr_dynamics.rnea(chain, q, zero, unit, gravity=np.zeros(3)) - bias
    return mass


def synthesize(fmu_path, friction, coefficients, offset, description=URDF, duration=12.0, step=1e-3, every=5):
    """A recording the arm FMU itself makes: the FMU, with the given robot description and
    friction, is driven along reference_motion() by the feed-forward torque (rigid body and
    friction at the reference) plus a PD loop (gains scaled by the mass matrix, 5 Hz) that keeps
    the open-loop unstable arm on the reference. Sampled every `every` steps: q, qd from the
    FMU, qdd by central differences of qd over one step, and tau the torque that acted around
    the sample (the mean of the two held steps) plus the sensor offset. No noise.
    Returns (t, q, qd, qdd, tau, q_ref)."""
    from lwr_identification import fmu as lwr_fmu
    chain = lwr_dynamics.read_urdf(description)
    n = int(round(duration / step))
    t_mid = (np.arange(n) + 0.5) * step
    q_ref, qd_ref, qdd_ref = reference_motion(t_mid)
    feed_forward = lwr_dynamics.rnea(chain, q_ref, qd_ref, qdd_ref) + friction.torque(qd_ref, coefficients)
    mass = mass_matrices(chain, q_ref)
    omega = 2 * np.pi * 5.0
    q0, qd0, _ = reference_motion([0.0])
    reals = fr.fmu_parameters(friction, coefficients)
    for j in range(7):
        reals[f"q[{j + 1}]"], reals[f"qd[{j + 1}]"] = float(q0[0, j]), float(qd0[0, j])
    x = np.zeros((n + 1, 14))
    u = np.zeros((n, 7))
    with lwr_fmu.ArmFmu(fmu_path, "synthesis") as fmu:
        fmu.start(0.0, reals, {"solver": "arkode_erk", "limits_enabled": 0}, tolerance=1e-8,
                  strings={"robot_description": os.path.abspath(description)})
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


def perturbed_description(tmp, seed=21):
    """A consistent description unlike the reference (masses x0.7-1.3, CoMs moved by up to 3 cm,
    inertias scaled): the 'true' arm of the synthetic tests. Returns (path, phi)."""
    chain = lwr_dynamics.read_urdf(URDF)
    prior = rg.chain_parameters(chain)
    rng = np.random.default_rng(seed)
    phi = prior.copy()
    for i in range(chain.dof):
        m, c, I = rg.body_from_parameters(prior[10 * i:10 * i + 10])
        k = rng.uniform(0.7, 1.3)
        phi[10 * i:10 * i + 10] = rg.body_parameters(k * m, c + rng.uniform(-0.03, 0.03, 3), k * rng.uniform(0.8, 1.2) * I)
    path = os.path.join(tmp, "true_arm.urdf")
    urdf.write_identified_urdf(URDF, path, chain, phi, np.zeros(7), np.zeros(7), ["synthetic"])
    return path, rg.chain_parameters(lwr_dynamics.read_urdf(path))


TRUE_FRICTION = np.array([[1.2, 0.5, 0.4], [0.0, 0.8, 0.0], [0.4, 0.0, 0.0], [0.2, 0.4, 0.3], [0.0, 0.6, 1.0],
                          [0.3, 0.1, 0.1], [0.1, 0.05, 0.0]])  # viscous, Coulomb, Stribeck per joint
TRUE_OFFSET = np.array([0.8, 0.7, -0.1, -0.3, -0.7, 0.5, -0.1])


class SyntheticIdentification(unittest.TestCase):
    """The identification recovers what the arm FMU itself was given: base parameters, friction
    (with its Stribeck peak) and sensor offsets, without noise and with it."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.data = None
        if OPTIONS.fmu and os.path.isfile(os.path.join(OPTIONS.fmu, "modelDescription.xml")):
            cls.description, cls.phi_true = perturbed_description(cls.tmp.name)
            cls.data = synthesize(OPTIONS.fmu, fr.STRIBECK, TRUE_FRICTION, TRUE_OFFSET, cls.description)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def samples(self, noise=False):
        require_fmu(self)
        t, q, qd, qdd, tau, q_ref = self.data
        if noise:
            # Noise of the size the real recording's filtered signals leave.
            rng = np.random.default_rng(4)
            q, qd = q + rng.normal(0, 1e-4, q.shape), qd + rng.normal(0, 1e-3, qd.shape)
            qdd, tau = qdd + rng.normal(0, 0.02, qdd.shape), tau + rng.normal(0, 0.05, tau.shape)
        chain = lwr_dynamics.read_urdf(URDF)  # the fit knows only the reference description
        return chain, fitting.Samples(Y=rg.regressor(chain, q, qd, qdd), q=q, qd=qd, tau=tau)

    def test_the_fmu_followed_the_excitation(self):
        require_fmu(self)
        t, q, qd, qdd, tau, q_ref = self.data
        ref = q_ref[np.round(t / 1e-3).astype(int) - 1]
        self.assertLess(np.abs(q - ref).max(), 0.05)  # the 5 Hz loop lags the 1 Hz harmonics by a few degrees
        self.assertGreater(np.abs(qd).max(), 0.8)

    def standard_errors(self, s, base, sigma):
        """Standard errors of the base parameters, friction and offsets of the least-squares fit
        for white torque noise of sigma [N m]: sigma sqrt(diag((A^T A)^-1))."""
        A = np.concatenate([base.regressor(s.Y), fitting._friction_block(fr.STRIBECK, s.qd, 7)], axis=-1)
        A = A.reshape(s.count * 7, -1)
        return sigma * np.sqrt(np.diag(np.linalg.inv(A.T @ A))), A

    def truth(self, base):
        return np.concatenate([base.K @ self.phi_true, np.column_stack([TRUE_FRICTION, TRUE_OFFSET]).ravel()])

    @staticmethod
    def estimate(model):
        return np.concatenate([model.base_theta, np.column_stack([model.coefficients, model.offset]).ravel()])

    def test_base_parameters_are_recovered(self):
        chain, s = self.samples()
        base = rg.base_parameters(chain)
        model = fitting.fit_base_ols(s, base, fr.STRIBECK)
        # Without noise the fit is exact up to the one-step differences of qdd and the held
        # torques: what ties the FMU's dynamics, friction and Stribeck peak to the fitted model.
        # Every base parameter, friction coefficient and offset is then within half the standard
        # error that 0.05 N m of torque noise would leave (worst seen 0.49 of it): the poorly
        # excited base parameters to their precision, the well excited ones far better.
        se, _ = self.standard_errors(s, base, 0.05)
        z = np.abs(self.estimate(model) - self.truth(base)) / se
        self.assertLess(float(z.max()), 1.0, f"parameter {int(np.argmax(z))}")
        np.testing.assert_allclose(model.coefficients, TRUE_FRICTION, atol=3e-3)
        np.testing.assert_allclose(model.offset, TRUE_OFFSET, atol=3e-3)
        self.assertTrue(np.all(fitting.rms_error(model, s) < 0.01))
        # The well excited base parameters (relative standard error below 1 %) to 0.5 %.
        truth = base.K @ self.phi_true
        relative_se = se[:base.count] / np.maximum(np.abs(truth), 1e-3)
        well = relative_se < 0.01
        self.assertGreaterEqual(int(well.sum()), 5)
        np.testing.assert_allclose(model.base_theta[well], truth[well], rtol=5e-3)
        # The description's values are far from these: the fit did move.
        scale = np.maximum(np.abs(truth), 1e-3)
        self.assertGreater(float(np.max(np.abs(base.K @ rg.chain_parameters(chain) - truth) / scale)), 0.1)

    def test_base_parameters_with_noise_are_within_their_standard_errors(self):
        chain, s = self.samples(noise=True)
        base = rg.base_parameters(chain)
        model = fitting.fit_base_ols(s, base, fr.STRIBECK)
        # Ordinary least squares: standard errors sigma sqrt(diag((A^T A)^-1)), sigma from the
        # residual. The noise on qdd enters through the regressor too, so the bound is loose for
        # the heavy links; 5 standard errors for every base parameter, coefficient and offset.
        r = s.tau - model.predict(s)
        unit_se, A = self.standard_errors(s, base, 1.0)
        sigma = float(np.sqrt(np.sum(np.square(r)) / (A.shape[0] - A.shape[1])))
        se = sigma * unit_se
        z = np.abs(self.estimate(model) - self.truth(base)) / se
        self.assertLess(float(z.max()), 5.0, f"parameter {int(np.argmax(z))} is {z.max():.1f} standard errors off")
        self.assertGreater(float(np.median(z)), 0.1)  # the standard errors are not absurdly wide
        self.assertLess(sigma, 0.12)

    def test_consistent_fit_recovers_the_arm_and_keeps_every_link_consistent(self):
        chain, s = self.samples(noise=True)
        prior = rg.chain_parameters(chain)
        base = rg.base_parameters(chain)
        model = fitting.ConsistentFit(s, prior, fr.STRIBECK).solve(1e-6)
        for i, body in enumerate(chain.bodies):
            c = rg.consistency(model.phi[10 * i:10 * i + 10])
            self.assertTrue(c.consistent, f"{body.name}: {c}")
            # the margin: J - 1e-3 J0 is positive semidefinite
            J, J0 = rg.pseudo_inertia(model.phi[10 * i:10 * i + 10]), rg.pseudo_inertia(prior[10 * i:10 * i + 10])
            self.assertGreater(np.linalg.eigvalsh(J - fitting.CONSISTENCY_MARGIN * J0).min(), -1e-9)
        # It explains the torques to the noise, and along the motion (the clean states) it
        # predicts the true arm's rigid-body torques: what the data determine, it has found.
        e = fitting.rms_error(model, s)
        self.assertTrue(np.all(e < 0.1), e)
        _, clean = self.samples(noise=False)
        difference = np.sqrt(np.mean(np.square(clean.Y @ model.phi - clean.Y @ self.phi_true), axis=0))
        self.assertTrue(np.all(difference < 0.05), difference)
        np.testing.assert_allclose(model.coefficients, TRUE_FRICTION, atol=0.05)
        np.testing.assert_allclose(model.offset, TRUE_OFFSET, atol=0.02)
        # What the data cannot see stays at the description's value: among all parameters with
        # the fitted base parameters, the fit is the one nearest the description in the
        # regulariser's metric, so that metric's gradient has no component along the null
        # space of the base parameters (where no link is at its consistency margin).
        _, _, Vt = np.linalg.svd(base.K)
        null = Vt[base.count:]
        for lam in (1e-2, 10.0):
            fit = fitting.ConsistentFit(s, prior, fr.STRIBECK).solve(lam)
            M = fitting.regulariser(prior)
            gradient = M.T @ M @ (fit.phi - prior)
            self.assertGreater(np.linalg.norm(gradient), 1e-2)  # the fit did move away from the description
            self.assertLess(np.linalg.norm(null @ gradient), 1e-4 * np.linalg.norm(gradient), lam)
        # And data made by the description itself give the description back.
        same = fitting.Samples(Y=s.Y, q=s.q, qd=s.qd, tau=s.Y @ prior)
        np.testing.assert_allclose(fitting.ConsistentFit(same, prior, fr.STRIBECK).solve(1e-2).phi, prior, atol=1e-6)

    def test_the_stribeck_term_is_kept_where_it_carries_over(self):
        # The FMU's arm has a Stribeck peak on joints 1, 4, 5 and 6 (0.4, 0.3, 1.0, 0.1 N m) and
        # none on 2, 3 and 7. Fitted on alternate 0.5 s windows and judged on the others, the
        # per-joint choice keeps the term on the big peaks and leaves it off where there is none.
        chain, s = self.samples(noise=True)
        prior = rg.chain_parameters(chain)
        t = self.data[0]
        fitted_rows = (np.floor(t / 0.5) % 2 == 0)
        fitted, held_out = s.rows(fitted_rows), s.rows(~fitted_rows)
        lam = 1e-6
        models = {"inertial_friction": fitting.ConsistentFit(fitted, prior, fr.VISCOUS_COULOMB).solve(lam),
                  "inertial_friction_stribeck": fitting.ConsistentFit(fitted, prior, fr.STRIBECK).solve(lam)}
        pooled = {n: fitting.rms_error(m, held_out) for n, m in models.items()}
        chosen = identify.choose_stribeck_joints(chain, fitted, held_out, lam)
        self.assertTrue({0, 3, 4} <= set(chosen), chosen)
        self.assertFalse({1, 2, 6} & set(chosen), chosen)
        per_joint = identify.fit_stribeck_per_joint(chain, fitted, lam, chosen)
        k = per_joint.friction.terms.index("stribeck")
        for j in range(chain.dof):
            if j not in chosen:
                self.assertEqual(per_joint.coefficients[j, k], 0.0, j)  # held at zero, exactly
        np.testing.assert_allclose(per_joint.coefficients[list(chosen)], TRUE_FRICTION[list(chosen)], atol=0.06)
        # On the data not fitted it is as good as the term everywhere (to the noise), better
        # than the term nowhere on the chosen joints.
        e = fitting.rms_error(per_joint, held_out)
        self.assertTrue(np.all(e < pooled["inertial_friction_stribeck"] + 0.005), (e, pooled))
        self.assertTrue(np.all(e[list(chosen)] < pooled["inertial_friction"][list(chosen)]), (e, pooled))
        # The term on every joint and on none are the two fits above (the held coefficients'
        # unit diagonal changes nothing else): the same torques and friction, to the
        # semidefinite solver's tolerance (the parameters the data do not determine may differ).
        for joints, name in ((tuple(range(chain.dof)), "inertial_friction_stribeck"), ((), "inertial_friction")):
            m = identify.fit_stribeck_per_joint(chain, fitted, lam, joints)
            np.testing.assert_allclose(m.predict(held_out), models[name].predict(held_out), atol=1e-4, err_msg=name)
            k = len(models[name].friction.terms)
            np.testing.assert_allclose(m.coefficients[:, :k], models[name].coefficients, atol=1e-4, err_msg=name)

    def test_the_consistency_constraints_bind_where_least_squares_breaks_them(self):
        # A quarter of the samples (the first 3 s): least squares on the base parameters gives
        # parameters no consistent arm has, the constrained fit does not.
        chain, s = self.samples(noise=True)
        short = s.rows(np.arange(s.count) < s.count // 4)
        prior = rg.chain_parameters(chain)
        model = fitting.ConsistentFit(short, prior, fr.VISCOUS_COULOMB).solve(0.0)
        for i, body in enumerate(chain.bodies):
            self.assertTrue(rg.consistency(model.phi[10 * i:10 * i + 10]).consistent, body.name)
        # lambda = 0: nothing but the LMIs keeps it near the description, and cvxopt still ends
        # with a solution (status optimal or at its tolerance).
        self.assertTrue(np.all(np.isfinite(model.phi)))


class RealRecordings(unittest.TestCase):
    """The checked-in identification is what scripts/identify makes of the shared recordings."""

    @classmethod
    def setUpClass(cls):
        cls.models = None

    def fitted(self):
        paths_ = require_recordings(self)
        if RealRecordings.models is None:
            chain = lwr_dynamics.read_urdf(URDF)
            parts, protocol = identify.load_parts(chain, paths_, [], holdout.Protocol.parse("speed"))
            fitted = fitting.Samples.stack([p.samples for p in parts if p.role == "fitted"])
            speed = holdout.Protocol("speed").fix([p.recording for p in parts if p.role == "fitted"])
            # The per-joint Stribeck model on the joints the checked-in identification chose
            # (with a --check recording that ../shared may not have: docs/identification.md).
            with open(IDENTIFICATION) as f:
                stored = json.load(f)["models"].get(identify.PER_JOINT)
            joints = None if stored is None else tuple(j - 1 for j in stored["stribeck_joints"])
            models, notes, base = identify.fit_models(chain, fitted, speed, progress=lambda *a: None,
                                                      stribeck_joints=joints)
            RealRecordings.models, RealRecordings.parts, RealRecordings.protocol = models, parts, protocol
        return RealRecordings.models, RealRecordings.parts, RealRecordings.protocol

    def test_checked_in_identification_is_reproduced(self):
        models, parts, protocol = self.fitted()
        with open(IDENTIFICATION) as f:
            stored = json.load(f)
        self.assertEqual(stored["hold_out"]["kind"], "speed")
        self.assertAlmostEqual(stored["hold_out"]["threshold"], protocol.threshold, places=10)
        for f in stored["provenance"]["recordings"]:
            path = os.path.join(recordings_dir(), os.path.basename(f["file"]))
            if f["role"] == "check" and not os.path.isfile(path):
                continue  # a --check recording the shared data do not hold (docs/identification.md)
            self.assertEqual(f["sha256"], paths.sha256(path))
        shipped = stored["shipped_model"]
        self.assertIn(shipped, models)
        for name, m in models.items():
            if not m.fitted:
                continue
            entry = stored["models"][name]
            np.testing.assert_allclose(m.offset, entry["offset_N_m"], atol=2e-6, err_msg=name)
            friction, coefficients = fr.model_from_json(entry)
            np.testing.assert_allclose(m.coefficients, coefficients, atol=2e-6, err_msg=name)
        # The identified description holds the shipped model's inertial parameters.
        back = rg.chain_parameters(lwr_dynamics.read_urdf(IDENTIFIED_URDF))
        np.testing.assert_allclose(back, models[shipped].phi, rtol=1e-8, atol=1e-10)
        # ... and its errors on the held-out data are the ones the JSON reports.
        unseen, _, pooled, _ = identify.error_tables(models, parts)
        checked = {f["file"] for f in stored["provenance"]["recordings"] if f["role"] == "check"}
        for file, rows in stored["rms_torque_error_N_m"].items():
            if file not in unseen:
                self.assertIn(file, checked)  # a --check recording the shared data do not hold
                continue
            for name, e in rows.items():
                if name in unseen[file]:
                    np.testing.assert_allclose(unseen[file][name], e, atol=1e-4, err_msg=f"{file} {name}")

    def test_every_fitted_link_is_physically_consistent(self):
        models, _, _ = self.fitted()
        chain = lwr_dynamics.read_urdf(URDF)
        for name, m in models.items():
            if m.phi is None or not m.fitted or name == "friction_only" or name.startswith("friction_only"):
                continue
            for i, body in enumerate(chain.bodies):
                c = rg.consistency(m.phi[10 * i:10 * i + 10])
                self.assertTrue(c.consistent, f"{name} {body.name}: {c}")
        self.assertTrue(urdf.check_consistent(lwr_dynamics.read_urdf(IDENTIFIED_URDF)))

    def test_the_shipped_model_is_better_than_the_description_on_held_out_data(self):
        models, parts, _ = self.fitted()
        _, _, pooled, _ = identify.error_tables(models, parts)
        with open(IDENTIFICATION) as f:
            shipped = json.load(f)["shipped_model"]
        # Better than the rigid body alone and than the friction-only fit on every joint but
        # the wrist's last (joint 7 has no rigid-body torque to speak of: equal to 0.001 N m).
        self.assertTrue(np.all(pooled[shipped] < pooled["rigid_body"]), pooled)
        self.assertTrue(np.all(pooled[shipped][:6] < pooled["friction_only"][:6]), pooled)
        self.assertLess(abs(pooled[shipped][6] - pooled["friction_only"][6]), 0.001)
        # The unconstrained least-squares base parameters do not carry over to faster motion.
        self.assertGreater(pooled["base_parameters_ols"].max(), 2 * pooled[shipped].max())

    def test_the_reference_friction_is_reproduced(self):
        # resources/kuka_lwr4plus.urdf's <dynamics> came from the friction-only fit on all of
        # recording 1 (resources/identified/lwr4plus_friction.json): the same fit here.
        paths_ = require_recordings(self)
        with open(REFERENCE_FRICTION) as f:
            stored = json.load(f)
        self.assertEqual(stored["provenance"]["fitted_on"]["sha256"], paths.sha256(paths_[0]))
        chain = lwr_dynamics.read_urdf(URDF)
        r1 = lwr_data.read_recording(paths_[0])
        s = fitting.Samples(Y=rg.regressor(chain, r1.q, r1.qd, r1.qdd), q=r1.q, qd=r1.qd, tau=r1.tau)
        m = fitting.fit_friction_only(s, rg.chain_parameters(chain), fr.VISCOUS_COULOMB)
        np.testing.assert_allclose(m.coefficients[:, 0], stored["viscous_N_m_s_per_rad"], atol=1e-5)
        np.testing.assert_allclose(m.coefficients[:, 1], stored["coulomb_N_m"], atol=1e-5)
        np.testing.assert_allclose(m.offset, stored["offset_N_m"], atol=1e-5)
        np.testing.assert_allclose([j.friction for j in chain.joints], stored["coulomb_N_m"], atol=1e-3)


class ShippedModel(unittest.TestCase):
    """The arm FMU's defaults are the shipped model: its description, friction and scales."""

    def test_model_description_start_values(self):
        fmu = require_fmu(self)
        import xml.etree.ElementTree as ET
        with open(IDENTIFICATION) as f:
            d = json.load(f)
        friction, coefficients = fr.model_from_json(d["models"][d["shipped_model"]])
        expected = fr.fmu_parameters(friction, coefficients)
        starts = {}
        for v in ET.parse(os.path.join(fmu, "modelDescription.xml")).getroot().iter("ScalarVariable"):
            starts[v.get("name")] = v[0].get("start")
        for name, value in expected.items():
            self.assertEqual(float(starts[name]), value, name)
        self.assertEqual(starts["robot_description"], open_loop.FMU_RESOURCE["identified"])
        self.assertTrue(os.path.isfile(os.path.join(fmu, "resources", open_loop.FMU_RESOURCE["identified"])))
        self.assertTrue(os.path.isfile(os.path.join(fmu, "resources", open_loop.FMU_RESOURCE["reference"])))
        # The FMU's copy is the checked-in one.
        with open(os.path.join(fmu, "resources", open_loop.FMU_RESOURCE["identified"])) as a, open(IDENTIFIED_URDF) as b:
            self.assertEqual(a.read(), b.read())


class ValidationShortWindow(unittest.TestCase):
    """The FMU on a short stretch of recording 2 stays within the errors reported for all of it,
    and its defaults are the shipped model."""

    def test_errors_below_the_reported_figures(self):
        paths_ = require_recordings(self)
        fmu = require_fmu(self)
        with open(VALIDATION) as f:
            reported = json.load(f)
        r2 = lwr_data.read_recording(paths_[1])
        settings = reported["settings"]
        horizons = tuple(reported["configurations"]["identified"]["horizons_s"])
        names = ("reference", "identified", "fmu_default")
        # What the reported run told the FMU, not what the defaults say now.
        configurations = [open_loop.configuration_from_json(n, reported["configurations"][n]) for n in names]
        with open(IDENTIFICATION) as f:
            held = holdout.Protocol.from_json(json.load(f)["hold_out"]).held_out(r2)
        inside = held if settings["segments"] == "held_out" else None
        results = open_loop.validate(fmu, r2, configurations, horizons, spacing=settings["spacing_s"],
                                     step=settings["step_s"], solver=settings["solver"],
                                     tolerance=settings["relative_tolerance"], start=8.0, stop=13.0, inside=inside)
        for name in names:
            v = results[name]
            self.assertEqual(len(v.failures()), 0, [w.failure for w in v.failures()])
            self.assertGreaterEqual(len(v.windows), 4)
            p95 = np.array(reported["configurations"][name]["p95_abs_error_rad"])
            self.assertTrue(np.all(v.median() <= p95), f"{name}: median of the short stretch\n{v.median()}\nabove the "
                                                       f"reported 95th percentile\n{p95}")
        # The FMU's defaults are the shipped model: the same predictions as the identified
        # configuration, which sets every parameter.
        np.testing.assert_array_equal(results["fmu_default"].errors(), results["identified"].errors())
        # The identified model predicts the big joints 1, 2 and 4 better than holding still.
        ident, hold = results["identified"].median(), results["hold"].median()
        self.assertTrue(np.all(ident[0, [0, 1, 3]] < hold[0, [0, 1, 3]]), f"0.1 s medians: {ident[0]}, hold {hold[0]}")


class CommandLine(unittest.TestCase):
    """Bad input gives a message and a non-zero status, never a traceback; good input the
    documented JSON."""

    def run_script(self, script, *args, timeout=120):
        return subprocess.run([os.path.join(SCRIPTS, script), *args], capture_output=True, text=True, timeout=timeout)

    def test_identify_refuses_bad_input(self):
        run = self.run_script("identify", "--fit", "/nonexistent/recording.csv")
        self.assertEqual(run.returncode, 1, run.stderr)
        self.assertIn("/nonexistent/recording.csv: cannot read", run.stderr)
        self.assertNotIn("Traceback", run.stderr)
        run = self.run_script("identify", "--hold-out", "windows:-3", "--fit", "x.csv")
        self.assertEqual(run.returncode, 2)
        self.assertIn("the window length must be a positive number", run.stderr)
        run = self.run_script("identify", "--hold-out", "sometimes", "--fit", "x.csv")
        self.assertEqual(run.returncode, 2)
        self.assertIn("unknown hold-out protocol 'sometimes'", run.stderr)
        run = self.run_script("identify", "--regularisation", "-1", "--fit", "x.csv")
        self.assertEqual(run.returncode, 2)
        for joints in ("0", "2,x", "3,3"):
            run = self.run_script("identify", "--stribeck-joints", joints, "--fit", "x.csv")
            self.assertEqual(run.returncode, 2, joints)
            self.assertIn("--stribeck-joints", run.stderr)
            self.assertNotIn("Traceback", run.stderr)
        with tempfile.TemporaryDirectory() as tmp:
            bad = os.path.join(tmp, "bad.urdf")
            with open(bad, "w") as f:
                f.write("<robot><link name='a'/><link name='b'/></robot>")
            rng = np.random.default_rng(0)
            t = np.arange(300) * 0.005
            z = rng.normal(size=(300, 7))
            rec = os.path.join(tmp, "r.csv")
            lwr_data.write_recording(rec, t, z, z, z, z)
            run = self.run_script("identify", "--urdf", bad, "--fit", rec)
            self.assertEqual(run.returncode, 1)
            self.assertIn("2 root links", run.stderr)
            # Too few samples to fit 70 inertial parameters and the friction.
            short = os.path.join(tmp, "short.csv")
            lwr_data.write_recording(short, t[:100], z[:100], z[:100], z[:100], z[:100])
            run = self.run_script("identify", "--fit", short)
            self.assertEqual(run.returncode, 1)
            self.assertIn("fitted samples (at least 200", run.stderr)
            # A joint that never moves cannot be split by speed.
            still = z.copy()
            still[:, 3] = 0.0
            lwr_data.write_recording(rec, t, z, still, z, z)
            run = self.run_script("identify", "--fit", rec)
            self.assertEqual(run.returncode, 1)
            self.assertIn("joint(s) [4] never move", run.stderr)
            self.assertNotIn("Traceback", run.stderr)
            # A recording with a bad value is refused with its place (the reader's errors).
            with open(rec) as f:
                lines = f.read().splitlines()
            lines[5] = lines[5].replace(lines[5].split(",")[3], "inf", 1)
            with open(rec, "w") as f:
                f.write("\n".join(lines) + "\n")
            run = self.run_script("identify", "--fit", rec)
            self.assertEqual(run.returncode, 1)
            self.assertIn("row 6", run.stderr)

    def test_identify_on_a_synthetic_recording_writes_the_documented_json(self):
        fmu = require_fmu(self)
        with tempfile.TemporaryDirectory() as tmp:
            description, _ = perturbed_description(tmp)
            t, q, qd, qdd, tau, _ = synthesize(fmu, fr.STRIBECK, TRUE_FRICTION, TRUE_OFFSET, description, duration=6.0)
            fit_path, check_path = os.path.join(tmp, "fit.csv"), os.path.join(tmp, "check.csv")
            lwr_data.write_recording(fit_path, t, q, qd, qdd, tau)
            lwr_data.write_recording(check_path, t[::2], q[::2], qd[::2], qdd[::2], tau[::2])
            out_json, out_urdf = os.path.join(tmp, "id.json"), os.path.join(tmp, "id.urdf")
            # A weak pull toward the description: the synthetic arm is 30 % away from it, and
            # 6 s of a rich excitation determine it (the default pull suits the real recordings'
            # three distinct joint motions, docs/identification.md).
            run = self.run_script("identify", "--fit", fit_path, "--check", check_path, "--hold-out", "windows:1.5",
                                  "--regularisation", "1e-6", "--output", out_json, "--urdf-output", out_urdf, "--quiet")
            self.assertEqual(run.returncode, 0, run.stderr)
            self.assertIn("shipped model:", run.stdout)
            with open(out_json) as f:
                d = json.load(f)
            table = d["rms_torque_error_N_m"]
            self.assertEqual(set(table), {"fit.csv", "check.csv"})
            for file, rows in table.items():
                for model in ("rigid_body", "friction_only", "inertial_friction", "inertial_friction_stribeck",
                              "base_parameters_ols"):
                    self.assertEqual(len(rows[model]), 7, (file, model))
            self.assertIn(d["shipped_model"], table["check.csv"])
            # Made by the FMU with a Stribeck peak: that model explains the unseen data to ~1e-2.
            self.assertLess(max(table["check.csv"]["inertial_friction_stribeck"]), 0.05)
            self.assertGreater(max(table["check.csv"]["rigid_body"]), 0.5)
            self.assertEqual(d["hold_out"]["kind"], "windows")
            back = lwr_dynamics.read_urdf(out_urdf)
            self.assertTrue(urdf.check_consistent(back))

    def test_identify_checks_a_recording_of_ones_own_without_fitting(self):
        # No recording to fit (a clone without ../shared): --check judges the FMU's default model
        # as shipped. On torques that model itself made, its error is nil, the rigid body's not.
        chain = lwr_dynamics.read_urdf(URDF)
        shipped = identify.fmu_default_model(chain.dof)
        rng = np.random.default_rng(8)
        t = np.arange(400) * 0.005
        q, qd, qdd = reference_motion(t)
        s = fitting.Samples(Y=rg.regressor(chain, q, qd, qdd), q=q, qd=qd, tau=np.zeros_like(q))
        tau = shipped.predict(s) + rng.normal(0, 1e-3, q.shape)
        saved = identify.paths.shared_recordings
        with tempfile.TemporaryDirectory() as tmp:
            mine, out = os.path.join(tmp, "mine.csv"), os.path.join(tmp, "check.json")
            lwr_data.write_recording(mine, t, q, qd, qdd, tau)
            identify.paths.shared_recordings = lambda: None
            try:
                status = identify.main(["--check", mine, "--output", out, "--quiet"])
            finally:
                identify.paths.shared_recordings = saved
            self.assertEqual(status, 0)
            with open(out) as f:
                d = json.load(f)
        self.assertEqual(d["shipped_model"], "fmu_default")
        rows = d["rms_torque_error_N_m"]["mine.csv"]
        self.assertEqual(set(rows), {"rigid_body", "fmu_default"})
        self.assertLess(max(rows["fmu_default"]), 2e-3)
        self.assertGreater(max(rows["rigid_body"]), 0.3)
        # ... and asking for a description to be written with nothing to fit is refused.
        identify.paths.shared_recordings = lambda: None
        try:
            with self.assertRaises(SystemExit) as caught:
                identify.parse_args(["--check", "x.csv", "--urdf-output", "y.urdf"])
        finally:
            identify.paths.shared_recordings = saved
        self.assertEqual(caught.exception.code, 2)

    def test_validate_refuses_bad_input(self):
        run = self.run_script("validate_fmu.py", "--fmu", "/nonexistent/LwrArm", "x.csv")
        self.assertEqual(run.returncode, 1)
        self.assertIn("/nonexistent/LwrArm: no such FMU", run.stderr)
        run = self.run_script("validate_fmu.py", "--horizons", "0.1,0.0005", "--step", "0.001", "x.csv")
        self.assertEqual(run.returncode, 2)
        self.assertIn("not a multiple of the step", run.stderr)
        run = self.run_script("validate_fmu.py", "--configurations", "reference,wrong", "x.csv")
        self.assertEqual(run.returncode, 2)
        self.assertIn("unknown configuration 'wrong'", run.stderr)
        fmu = OPTIONS.fmu if OPTIONS.fmu and os.path.isdir(OPTIONS.fmu) else None
        if fmu:
            with tempfile.TemporaryDirectory() as tmp:
                bad = os.path.join(tmp, "bad.json")
                with open(bad, "w") as f:
                    f.write("{}")
                run = self.run_script("validate_fmu.py", "--fmu", fmu, "--identification", bad, "x.csv")
                self.assertEqual(run.returncode, 1)
                self.assertIn("not a JSON of scripts/identify", run.stderr)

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
