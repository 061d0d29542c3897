// The arm FMU's state: instances in parallel threads are independent and bit-identical to one
// alone; fmi2Get/SetFMUstate replays bit-exactly; a serialized state continues identically in a
// fresh instance, for every solver.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <thread>

#include "arm_runner.hpp"

namespace lwr::arm::testing {
namespace {

std::vector<fmi2ValueReference> state_vrs() {
  std::vector<fmi2ValueReference> vrs;
  for (int j = 1; j <= 7; ++j) {
    vrs.push_back(arm_description().vr("q[" + std::to_string(j) + "]"));
    vrs.push_back(arm_description().vr("qd[" + std::to_string(j) + "]"));
  }
  return vrs;
}

std::vector<double> read_state(FmuInstance& arm) {
  const auto vrs = state_vrs();
  std::vector<double> x(vrs.size());
  arm.fmu().fmi2GetReal(arm.component(), vrs.data(), vrs.size(), x.data());
  return x;
}

/// Steps motion 1 from t0 for n steps of 1 ms.
void step_motion1(FmuInstance& arm, double t0, int n) {
  const auto& md = arm_description();
  for (int k = 0; k < n; ++k) {
    const double t = t0 + k * 1e-3;
    const JointVector tau = motion1(t);
    for (int j = 0; j < 7; ++j) arm.set_real(md.vr("tau[" + std::to_string(j + 1) + "]"), tau[j]);
    ASSERT_EQ(arm.do_step(t, 1e-3), fmi2OK) << arm.log_text();
  }
}

bool bit_identical(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

class EverySolver : public ::testing::TestWithParam<Solver> {};

TEST_P(EverySolver, GetSetStateReplaysBitExactly) {
  FmuInstance arm(arm_binary(), arm_description().guid, arm_resource_uri());
  RunSettings s;
  s.solver = GetParam();
  configure(arm, s);
  step_motion1(arm, 0.0, 300);
  fmi2FMUstate saved = nullptr;
  ASSERT_EQ(arm.fmu().fmi2GetFMUstate(arm.component(), &saved), fmi2OK);
  step_motion1(arm, 0.3, 200);
  const auto first = read_state(arm);
  ASSERT_EQ(arm.fmu().fmi2SetFMUstate(arm.component(), saved), fmi2OK);
  step_motion1(arm, 0.3, 200);
  EXPECT_TRUE(bit_identical(first, read_state(arm)));
  arm.fmu().fmi2FreeFMUstate(arm.component(), &saved);
}

TEST_P(EverySolver, SerializedStateContinuesInAFreshInstance) {
  FmuInstance arm(arm_binary(), arm_description().guid, arm_resource_uri());
  RunSettings s;
  s.solver = GetParam();
  configure(arm, s);
  step_motion1(arm, 0.0, 250);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(arm.fmu().fmi2GetFMUstate(arm.component(), &state), fmi2OK);
  size_t size = 0;
  ASSERT_EQ(arm.fmu().fmi2SerializedFMUstateSize(arm.component(), state, &size), fmi2OK);
  std::vector<fmi2Byte> bytes(size);
  ASSERT_EQ(arm.fmu().fmi2SerializeFMUstate(arm.component(), state, bytes.data(), size), fmi2OK);
  arm.fmu().fmi2FreeFMUstate(arm.component(), &state);
  step_motion1(arm, 0.25, 150);

  // A fresh instance, initialised with other settings, takes everything from the bytes.
  FmuInstance fresh(arm_binary(), arm_description().guid, arm_resource_uri());
  configure(fresh, RunSettings{});
  fmi2FMUstate restored = nullptr;
  ASSERT_EQ(fresh.fmu().fmi2DeSerializeFMUstate(fresh.component(), bytes.data(), size, &restored), fmi2OK);
  ASSERT_EQ(fresh.fmu().fmi2SetFMUstate(fresh.component(), restored), fmi2OK) << fresh.log_text();
  fresh.fmu().fmi2FreeFMUstate(fresh.component(), &restored);
  step_motion1(fresh, 0.25, 150);
  EXPECT_TRUE(bit_identical(read_state(arm), read_state(fresh)));
  // A damaged copy is refused.
  bytes.resize(size / 2);
  fmi2FMUstate bad = nullptr;
  EXPECT_EQ(fresh.fmu().fmi2DeSerializeFMUstate(fresh.component(), bytes.data(), bytes.size(), &bad), fmi2Error);
}

INSTANTIATE_TEST_SUITE_P(Solvers, EverySolver,
                         ::testing::Values(Solver::cvode_bdf, Solver::cvode_adams, Solver::arkode_erk,
                                           Solver::arkode_dirk, Solver::rk4, Solver::euler));

/// The serialized state of an arm initialised with `solver`, not stepped.
std::vector<fmi2Byte> initialised_state(Solver solver) {
  FmuInstance arm(arm_binary(), arm_description().guid, arm_resource_uri());
  RunSettings s;
  s.solver = solver;
  configure(arm, s);
  fmi2FMUstate state = nullptr;
  EXPECT_EQ(arm.fmu().fmi2GetFMUstate(arm.component(), &state), fmi2OK);
  size_t size = 0;
  EXPECT_EQ(arm.fmu().fmi2SerializedFMUstateSize(arm.component(), state, &size), fmi2OK);
  std::vector<fmi2Byte> bytes(size);
  EXPECT_EQ(arm.fmu().fmi2SerializeFMUstate(arm.component(), state, bytes.data(), size), fmi2OK);
  arm.fmu().fmi2FreeFMUstate(arm.component(), &state);
  return bytes;
}

// Restoring a damaged state used the solver it held before checking it: the enumeration's
// value was taken from an empty optional. The field is found as the only bytes in which the
// states of two solvers differ.
TEST(ArmState, AStateWithAnUnknownSolverIsRefusedAndChangesNothing) {
  const auto bdf = initialised_state(Solver::cvode_bdf);
  auto bytes = initialised_state(Solver::rk4);
  ASSERT_EQ(bdf.size(), bytes.size());
  std::vector<std::size_t> differ;
  for (std::size_t i = 0; i < bytes.size(); ++i)
    if (bytes[i] != bdf[i]) differ.push_back(i);
  ASSERT_EQ(differ.size(), 1u) << "the solver's int32 (0 and 4 differ in one byte)";
  const std::int32_t unknown = 99;
  std::memcpy(bytes.data() + differ.front(), &unknown, sizeof unknown);

  FmuInstance arm(arm_binary(), arm_description().guid, arm_resource_uri());
  configure(arm, RunSettings{});
  step_motion1(arm, 0.0, 10);
  const auto before = read_state(arm);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(arm.fmu().fmi2DeSerializeFMUstate(arm.component(), bytes.data(), bytes.size(), &state), fmi2OK);
  EXPECT_EQ(arm.fmu().fmi2SetFMUstate(arm.component(), state), fmi2Error);
  EXPECT_TRUE(arm.logged("solver 99 is not a known method")) << arm.log_text();
  EXPECT_TRUE(bit_identical(read_state(arm), before));
  step_motion1(arm, 0.01, 10);
  arm.fmu().fmi2FreeFMUstate(arm.component(), &state);
}

TEST(ArmState, ParallelInstancesAreBitIdenticalToOneAlone) {
  RunSettings s;
  s.stop = 1.5;
  const Trajectory alone = run(motion1, s, 1500);
  std::vector<Trajectory> results(2);
  std::vector<std::thread> threads;
  for (int i = 0; i < 2; ++i) threads.emplace_back([&, i] { results[i] = run(motion1, s, 1500); });
  for (auto& t : threads) t.join();
  for (const auto& r : results) {
    ASSERT_EQ(r.status, fmi2OK);
    EXPECT_EQ(std::memcmp(r.final_q().data(), alone.final_q().data(), sizeof(JointVector)), 0);
    EXPECT_EQ(r.rhs_evaluations, alone.rhs_evaluations);
  }
}

}  // namespace
}  // namespace lwr::arm::testing
