// Cost of one 1 ms communication step for every method, on a 14-state nonlinear system (seven
// coupled pendulums) whose input torques jump at every communication point, as the arm's do.
// Counters: rhs = right-hand side evaluations per communication step, steps = internal steps
// per communication step, error = max |x - x_ref| after 1 s against a fine RK4 reference.
// The time includes the right-hand side; BM_Derivatives gives its cost alone, and the
// overhead/* rows measure the rest directly, on a system whose right-hand side costs nothing.
//
//   build-dir/tests/integrator/bench_integrator --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "lwr/integrator/integrator.h"
#include "test_systems.h"

namespace lwr::integrator {
namespace {

using testing::PendulumChain;

constexpr double kCommunicationStep = 1e-3;  // [s]
constexpr double kAccuracyHorizon = 1.0;     // [s]

/// Input torques of communication step k: a different phase per pendulum, so the chain moves
/// through its nonlinear range; piecewise constant over each step.
void set_inputs(PendulumChain& chain, long k, double amplitude) {
  const double t = static_cast<double>(k) * kCommunicationStep;
  for (int i = 0; i < PendulumChain::kPendulums; ++i)
    chain.u[i] = amplitude * std::sin(2.0 * M_PI * 1.5 * t + 0.9 * i);
}

/// Overdamped walls (eigenvalues -100 and -9900 /s at 1e6 /s^2): stiff for an explicit method
/// at a 1 ms communication step, like a joint-limit wall on a light wrist link.
double wall_damping(double wall_stiffness) { return wall_stiffness / 100.0; }

Eigen::VectorXd initial_state() {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * PendulumChain::kPendulums);
  for (int i = 0; i < PendulumChain::kPendulums; ++i) x(i) = 0.2 * std::cos(1.3 * i);
  return x;
}

/// Runs `steps` communication steps; returns the final state (empty on failure).
Eigen::VectorXd run(const Settings& settings, double wall_stiffness, double amplitude, long steps) {
  PendulumChain chain(wall_stiffness, wall_damping(wall_stiffness));
  Integrator integrator(chain, settings, 0.0, initial_state());
  for (long k = 0; k < steps; ++k) {
    set_inputs(chain, k, amplitude);
    if (!integrator.advance(static_cast<double>(k + 1) * kCommunicationStep).ok()) return {};
  }
  return integrator.state();
}

/// Error after kAccuracyHorizon against RK4 with 0.2 us steps (good to 1e-12 free, 1e-8 with the walls).
double error_against_reference(const Settings& settings, double wall_stiffness, double amplitude) {
  static std::map<std::pair<double, double>, Eigen::VectorXd> references;
  const long steps = std::lround(kAccuracyHorizon / kCommunicationStep);
  auto [it, inserted] = references.try_emplace({wall_stiffness, amplitude});
  if (inserted) {
    Settings reference;
    reference.method = Method::rk4;
    reference.fixed_step = 2e-7;
    reference.max_steps_per_advance = 100000;
    it->second = run(reference, wall_stiffness, amplitude, steps);
  }
  const Eigen::VectorXd x = run(settings, wall_stiffness, amplitude, steps);
  if (x.size() == 0) return std::nan("");
  return (x - it->second).cwiseAbs().maxCoeff();
}

void advance_benchmark(benchmark::State& state, Settings settings, double wall_stiffness,
                       double amplitude) {
  PendulumChain chain(wall_stiffness, wall_damping(wall_stiffness));
  Integrator integrator(chain, settings, 0.0, initial_state());
  long k = 0;
  long failures = 0;
  for (auto _ : state) {
    set_inputs(chain, k, amplitude);
    AdvanceResult result = integrator.advance(static_cast<double>(k + 1) * kCommunicationStep);
    if (!result.ok()) {
      ++failures;
      integrator.set_state(static_cast<double>(k + 1) * kCommunicationStep, initial_state());
    }
    ++k;
  }
  const double n = static_cast<double>(k);
  state.counters["rhs"] = static_cast<double>(integrator.statistics().rhs_evaluations) / n;
  state.counters["steps"] = static_cast<double>(integrator.statistics().steps) / n;
  state.counters["jac"] = static_cast<double>(integrator.statistics().jacobian_evaluations) / n;
  state.counters["failed"] = static_cast<double>(failures);
  state.counters["error"] = error_against_reference(settings, wall_stiffness, amplitude);
}

/// Seven uncoupled damped oscillators, x' = A x, for nothing but the wrapper's and the
/// solver's own cost: its right-hand side takes a few nanoseconds.
class CheapSystem : public OdeSystem {
 public:
  int size() const override { return 14; }
  int derivatives(double, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xdot) override {
    xdot.head(7) = x.tail(7);
    xdot.tail(7) = -100.0 * x.head(7) - 0.5 * x.tail(7);
    return 0;
  }
};

// Time per 1 ms communication step with a negligible right-hand side: the overhead of the
// restart, the solver's steps and this wrapper, per method at rtol 1e-6.
void BM_Overhead(benchmark::State& state, Method method) {
  CheapSystem system;
  Settings settings;
  settings.method = method;
  settings.fixed_step = 1e-4;
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(14);
  x0.head(7).setConstant(0.1);
  Integrator integrator(system, settings, 0.0, x0);
  long k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(integrator.advance(static_cast<double>(++k) * kCommunicationStep));
  }
  const double n = static_cast<double>(k);
  state.counters["rhs"] = static_cast<double>(integrator.statistics().rhs_evaluations) / n;
  state.counters["steps"] = static_cast<double>(integrator.statistics().steps) / n;
}

// The same communication step driven by ERKStep directly, restarted the same way, without
// this wrapper: overhead/arkode_erk minus this is what the wrapper itself costs.
void BM_RawErkStep(benchmark::State& state) {
  CheapSystem system;
  auto rhs = [](double, N_Vector x, N_Vector xdot, void* user_data) {
    Eigen::Map<const Eigen::VectorXd> x_map(N_VGetArrayPointer(x), 14);
    Eigen::Map<Eigen::VectorXd> xdot_map(N_VGetArrayPointer(xdot), 14);
    return static_cast<CheapSystem*>(user_data)->derivatives(0.0, x_map, xdot_map);
  };
  SUNContext context = nullptr;
  SUNContext_Create(nullptr, &context);
  N_Vector y = N_VNew_Serial(14, context);
  N_VConst(0.0, y);
  for (int i = 0; i < 7; ++i) N_VGetArrayPointer(y)[i] = 0.1;
  void* erk = ERKStepCreate(rhs, 0.0, y, context);
  ERKStepSetUserData(erk, &system);
  ERKStepSStolerances(erk, 1e-6, 1e-8);
  ERKStepSetTableNum(erk, ARKODE_BOGACKI_SHAMPINE_4_2_3);
  long k = 0;
  double hint = 0.0;
  for (auto _ : state) {
    const double t = static_cast<double>(k) * kCommunicationStep;
    const double t_out = static_cast<double>(++k) * kCommunicationStep;
    ERKStepReInit(erk, rhs, t, y);
    ERKStepSetInitStep(erk, hint);
    ERKStepSetStopTime(erk, t_out);
    double t_reached = t;
    ERKStepEvolve(erk, t_out, y, &t_reached, ARK_NORMAL);
    ERKStepGetCurrentStep(erk, &hint);
  }
  ERKStepFree(&erk);
  N_VDestroy(y);
  SUNContext_Free(&context);
}
BENCHMARK(BM_RawErkStep)->Unit(benchmark::kMicrosecond);

void BM_Derivatives(benchmark::State& state) {
  PendulumChain chain(1e6, wall_damping(1e6));
  set_inputs(chain, 3, 20.0);
  Eigen::VectorXd x = initial_state(), xdot(x.size());
  for (auto _ : state) {
    chain.derivatives(0.0, x, xdot);
    benchmark::DoNotOptimize(xdot.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Derivatives);

void register_benchmarks() {
  for (Method method : kAllMethods) {
    const std::string name = "overhead/" + std::string(method_name(method));
    benchmark::RegisterBenchmark(name.c_str(), BM_Overhead, method)->Unit(benchmark::kMicrosecond);
  }
  struct Case {
    const char* name;
    double wall_stiffness;  // [rad/s^2 per rad]
    double amplitude;       // [rad/s^2]
  };
  // "free": smooth motion, non-stiff. "walls": the inputs push several pendulums into joint-
  // limit walls of 1e6 /s^2 (stiff while in contact).
  const Case cases[] = {{"free", 0.0, 20.0}, {"walls", 1e6, 60.0}};
  for (const Case& c : cases) {
    for (double tolerance : {1e-4, 1e-6, 1e-8}) {
      for (Method method : kAllMethods) {
        if (!is_adaptive(method) && tolerance != 1e-6) continue;
        // "continued": Restart::on_input_change with no notification, so the methods keep
        // their history across the jumps: wrong for ERK and Adams (see the error), but it
        // prices the restart.
        for (Restart restart : {Restart::every_advance, Restart::on_input_change}) {
          if (restart == Restart::on_input_change && (!is_adaptive(method) || tolerance != 1e-6))
            continue;
          Settings settings;
          settings.method = method;
          settings.relative_tolerance = tolerance;
          settings.absolute_tolerance = tolerance;
          settings.fixed_step = 1e-4;
          settings.restart = restart;
          char tolerance_text[16];
          std::snprintf(tolerance_text, sizeof tolerance_text, "%g", tolerance);
          std::string name = std::string(c.name) + "/" + std::string(method_name(method));
          name += is_adaptive(method) ? std::string("/tol:") + tolerance_text : std::string("/h:1e-4");
          if (restart == Restart::on_input_change) name += "/continued";
          benchmark::RegisterBenchmark(name.c_str(), advance_benchmark, settings, c.wall_stiffness,
                                       c.amplitude)
              ->Unit(benchmark::kMicrosecond);
        }
      }
    }
  }
}

}  // namespace
}  // namespace lwr::integrator

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  lwr::integrator::register_benchmarks();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
