// The energy residual of a power bond against the theory, on the mass-spring oscillator split in
// two mock slaves (oscillator.hpp): one step's residual is second order in the step, its sum over
// a fixed interval first order, and both are the energy the zero-order hold created, to leading
// order; an applied effort replaces the held one, and the units' factor scales the power.
#include "master/power_bond.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "master/error.hpp"
#include "master/execution.hpp"
#include "oscillator.hpp"

namespace lwr::master {
namespace {

using testing::Oscillator;

constexpr double m = 1.0, k = 100.0;  // omega = 10 rad/s

struct FixedRun {
  ExecutionResult result;
  double energy_gain;  ///< E(stop) - E(0) of the slaves' states [J]
};

/// Gauss-Seidel at a fixed step h from (x0, v0) to `stop`, with the bond measured.
FixedRun run_fixed(double x0, double v0, double h, double stop) {
  Oscillator o(m, k, x0, v0);
  Algorithm& algorithm = o.algorithm();
  ExecutionSettings s;
  s.stop_time = stop;
  s.step_size = h;
  ExecutionHooks hooks;
  FixedRun run{execute(algorithm, s, hooks, &o.bonds()), 0.0};
  EXPECT_EQ(run.result.status, ExecutionStatus::completed) << run.result.message;
  EXPECT_TRUE(run.result.residual_measured);
  run.energy_gain = o.energy() - o.initial_energy();
  return run;
}

TEST(PowerBonds, TheResidualOfOneStepIsSecondOrderInTheStep) {
  // From x0 = 0.1 m, v0 = 1 m/s: dE = h/2 k (x1 - x0) v1 = k v0^2 h^2 / 2 (1 - 15 h + ...).
  const double x0 = 0.1, v0 = 1.0;
  double previous = 0.0;
  for (double h = 1e-3; h > 5e-5; h /= 2) {
    const FixedRun run = run_fixed(x0, v0, h, h);
    ASSERT_EQ(run.result.steps, 1u);
    const double dE = run.result.total_residual;
    EXPECT_NEAR(dE / (0.5 * k * v0 * v0 * h * h), 1.0, 20.0 * h) << "h = " << h;
    // It is the energy the held force created, k (x1 - x0)^2 / 2, up to O(h) relatively.
    EXPECT_NEAR(dE / run.energy_gain, 1.0, 10.0 * h) << "h = " << h;
    EXPECT_EQ(run.result.largest_residual, std::abs(dE));
    if (previous > 0.0) EXPECT_NEAR(previous / dE, 4.0, 0.05) << "halving h = " << 2 * h;
    previous = dE;
  }
}

TEST(PowerBonds, TheResidualSummedOverAFixedIntervalIsFirstOrder) {
  // Over 1 s (1.6 periods) the steps add up to h/2 k integral of v^2 dt: first order in h, and
  // again the energy the co-simulation gained.
  const double x0 = 0.1, v0 = 0.0;
  double previous = 0.0, previous_gap = 0.0;
  for (double h = 1e-3; h > 2e-4; h /= 2) {
    const FixedRun run = run_fixed(x0, v0, h, 1.0);
    const double sum = run.result.total_residual;
    EXPECT_GT(sum, 0.0) << "a held effort creates energy here";
    const double gap = std::abs(sum / run.energy_gain - 1.0);
    EXPECT_LT(gap, 0.02) << "h = " << h << ": residuals " << sum << " J, energy gained " << run.energy_gain << " J";
    if (previous > 0.0) {
      EXPECT_NEAR(previous / sum, 2.0, 0.05) << "halving h = " << 2 * h;
      EXPECT_LT(gap, previous_gap) << "h = " << h;
    }
    previous = sum;
    previous_gap = gap;
  }
}

// The residual compares the effort the flow side held with the effort side's at the end of the
// step, computed from the flow at the end: Gauss-Seidel with the flow side first. Stepped the
// other way round, or with Jacobi, the effort read at the end comes from the flow of the start,
// and the same formula gives the step before's mismatch (here 1.42e-3 J against 1.46e-3 J created
// by the reversed order, and 1.43e-3 J against 4.36e-3 J by Jacobi): refused.
TEST(PowerBonds, AreMeasuredOnlyWhenTheFlowSideStepsBeforeTheEffortSide) {
  struct Case {
    AlgorithmKind kind;
    std::vector<std::size_t> order;
    const char* message;
  };
  const std::vector<Case> cases = {
      {AlgorithmKind::gauss_seidel, {1, 0},
       "power bond \"spring\": the effort's instance \"spring\" steps before the flow's instance \"mass\""},
      {AlgorithmKind::jacobi, {0, 1}, "Jacobi steps every slave on the values of the start of the step"},
  };
  for (const Case& c : cases) {
    Oscillator o(m, k, 0.1, 1.0);
    Algorithm algorithm({&o.mass, &o.spring}, o.connections(), c.kind, c.order, PowerBonds::monitored(o.bond_ids()));
    try {
      PowerBonds bonds(algorithm, o.bond_ids());
      ExecutionSettings s;
      s.stop_time = 0.1;
      s.step_size = 1e-3;
      ExecutionHooks hooks;
      const ExecutionResult r = execute(algorithm, s, hooks, &bonds);
      ADD_FAILURE() << "measured: " << r.total_residual << " J, while the energy rose by "
                    << o.energy() - o.initial_energy() << " J";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
}

// A side that integrates the coupling along its step reports the effort it applied at the end;
// the residual then compares that one, not the held value, with the other side's.
TEST(PowerBonds, AnAppliedEffortReplacesTheHeldOneAndTheUnitsFactorScalesThePower) {
  std::vector<std::string> journal;
  testing::MockSlave a("a", journal), b("b", journal);
  // a: input e (vr 0), outputs f (vr 1) and applied (vr 2); b: input f (vr 0), output e (vr 1).
  a.reals = {{0, 3.0}, {1, 2.0}, {2, 0.0}};
  b.reals = {{0, 2.0}, {1, 3.0}};
  a.step = [](testing::MockSlave& self, double, double) {
    self.reals[1] = 4.0;  // flow at the end
    self.reals[2] = 7.5;  // what a applied at the end
    return StepResult::accepted;
  };
  b.step = [](testing::MockSlave& self, double, double) {
    self.reals[1] = 5.0;  // effort at the end
    return StepResult::accepted;
  };
  const VariableId a_e{0, ValueType::real, 0}, a_f{0, ValueType::real, 1}, a_applied{0, ValueType::real, 2};
  const VariableId b_f{1, ValueType::real, 0}, b_e{1, ValueType::real, 1};
  for (const bool applied : {false, true}) {
    a.reals[1] = 2.0;
    b.reals[1] = 3.0;
    // A flow in mm/s: effort x flow x 1e-3 is in W.
    const std::vector<PowerBondIds> ids = {
        {"ab", {{b_e, a_f, applied ? std::optional<VariableId>(a_applied) : std::nullopt, 1e-3}}}};
    Algorithm algorithm({&a, &b}, {{a_f, b_f}, {b_e, a_e}}, AlgorithmKind::gauss_seidel, {0, 1},
                        PowerBonds::monitored(ids));
    PowerBonds bonds(algorithm, ids);
    algorithm.propagate();
    bonds.before_step();
    ASSERT_FALSE(algorithm.step(0.0, 0.5));
    const StepResidual& r = bonds.after_step(0.5);
    ASSERT_EQ(r.energy.size(), 1u);
    // held 3 N or applied 7.5 N against b's 5 N, at the flow 4 mm/s, over 0.5 s
    const double a_effort = applied ? 7.5 : 3.0;
    EXPECT_DOUBLE_EQ(r.energy[0], 0.5 * 0.5 * (a_effort - 5.0) * 4.0 * 1e-3) << "applied: " << applied;
    EXPECT_DOUBLE_EQ(r.total, r.energy[0]);
    EXPECT_DOUBLE_EQ(r.level[0], 0.5 * a_effort * 4.0 * 1e-3);
  }
}

}  // namespace
}  // namespace lwr::master
