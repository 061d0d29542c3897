// The arm FMU stepped through its C API, as an importer steps it: both of the report's motions
// at 1 ms communication steps with each solver and tolerance, under the benchmark settings
// (viscous damping 1 N.m.s/rad on every joint, no Coulomb friction, limit walls of 1e4 N.m/rad
// and 10 N.m.s/rad, start at rest at q = 0, torque sampled at the start of each step).
//
// Times are this thread's CPU time (clock_gettime(CLOCK_THREAD_CPUTIME_ID)): on a shared 2-core
// machine wall time also counts the waits for a core, which says nothing about the FMU.
// Counters: us_per_step (CPU time per communication step), rtf (real-time factor),
// rhs_per_step (forward-dynamics evaluations per step), err_final and err_max (largest joint
// error [rad] at the end and over the run against a reference at rtol 1e-12, atol 1e-14).
// Motion 1 is sensitive (a 1e-9 rad change of the start grows to 1e-5 rad by 5 s), so its
// errors are taken over the first 2 s, before the wrist's wall impacts, where the reference
// resolves it (err_final_5s gives the 5 s figure for information).
//
// Like for like with MuJoCo: motion 2 scaled to 10 N.m with limits off (MuJoCo's limits are a
// different model), the same URDF and damping; MuJoCo's RK4 at several time steps against the
// FMU's default solver, each with its final error against the same reference.
#include <benchmark/benchmark.h>

#include <time.h>

#include <cstdlib>
#include <map>

#include "arm_runner.hpp"
#include "chain_factory.hpp"
#if LWR_HAVE_MUJOCO
#include "mujoco_reference.hpp"
#endif

namespace {

using namespace lwr::arm::testing;

double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

struct Case {
  const char* motion;
  TorqueProfile torque;
  bool limits;
  double horizon;  ///< errors are measured up to here [s]
};

Case motion_case(int id) {
  switch (id) {
    case 1: return {"motion1", motion1, true, 2.0};
    case 2: return {"motion2", motion2(), true, 5.0};
    default: return {"motion2_10Nm_nolimits", motion2(10.0), false, 5.0};
  }
}

/// The reference of a case, computed once: ERK at rtol 1e-12, atol 1e-14, every step recorded.
const Trajectory& reference(int id) {
  static std::map<int, Trajectory> cache;
  auto it = cache.find(id);
  if (it != cache.end()) return it->second;
  const Case c = motion_case(id);
  RunSettings s;
  s.solver = Solver::arkode_erk;
  s.relative_tolerance = 1e-12;
  s.absolute_tolerance = 1e-14;
  s.limits = c.limits;
  return cache.emplace(id, run(c.torque, s, 1)).first->second;
}

void errors(const Trajectory& r, const Trajectory& ref, double horizon, benchmark::State& state) {
  double err_max = 0.0, err_horizon = 0.0;
  for (size_t i = 0; i < r.t.size() && i < ref.t.size(); ++i) {
    if (r.t[i] > horizon + 1e-9) break;
    const double e = max_abs_difference(r.q[i], ref.q[i]);
    err_max = std::max(err_max, e);
    err_horizon = e;
  }
  state.counters["err_final"] = err_horizon;
  state.counters["err_max"] = err_max;
  if (horizon < 5.0) state.counters["err_final_5s"] = max_abs_difference(r.final_q(), ref.final_q());
}

/// range(0): case id; range(1): solver; range(2): -log10(rtol) for adaptive, fixed step in us.
void Fmu(benchmark::State& state) {
  const Case c = motion_case(static_cast<int>(state.range(0)));
  RunSettings s;
  s.solver = static_cast<Solver>(state.range(1));
  s.limits = c.limits;
  const bool fixed = s.solver == Solver::rk4 || s.solver == Solver::euler;
  if (fixed) s.fixed_step = state.range(2) * 1e-6;
  else s.relative_tolerance = std::pow(10.0, -static_cast<double>(state.range(2)));
  // LWR_BENCH_NO_REFERENCE=1: the FMU's run alone, for a profiler (no errors are reported).
  const bool with_reference = std::getenv("LWR_BENCH_NO_REFERENCE") == nullptr;
  const Trajectory* ref = with_reference ? &reference(static_cast<int>(state.range(0))) : nullptr;
  Trajectory r;
  double seconds = 0.0;
  for (auto _ : state) {
    const double t0 = thread_seconds();
    r = run(c.torque, s, 1);
    seconds = thread_seconds() - t0;
    state.SetIterationTime(seconds);
  }
  const double steps = r.t_end / 1e-3;
  state.SetLabel(std::string(c.motion) + (r.status == fmi2OK ? "" : " DISCARD at t=" + std::to_string(r.t_end)));
  state.counters["us_per_step"] = 1e6 * seconds / steps;
  state.counters["rtf"] = r.t_end / seconds;
  state.counters["rhs_per_step"] = r.rhs_evaluations / steps;
  if (r.status == fmi2OK && ref) errors(r, *ref, c.horizon, state);
}

#if LWR_HAVE_MUJOCO
/// MuJoCo's RK4 on motion 2 at 10 N.m, limits off; range(0): time step in us.
void Mujoco_Rk4(benchmark::State& state) {
  const double dt = state.range(0) * 1e-6;
  lwr::bench::MujocoModel mj(lwr::physics::testing::read_text(lwr::physics::testing::arm_urdf_path()));
  mjModel* m = mj.model();
  // Rigid-body dynamics with viscous damping 1 N.m.s/rad: passive forces on, everything else off.
  m->opt.disableflags = mjDSBL_CONSTRAINT | mjDSBL_EQUALITY | mjDSBL_FRICTIONLOSS | mjDSBL_LIMIT | mjDSBL_CONTACT |
                        mjDSBL_ACTUATION | mjDSBL_SENSOR;
  for (int i = 0; i < m->nv; ++i) m->dof_damping[i] = 1.0;
  m->opt.integrator = mjINT_RK4;
  m->opt.timestep = dt;
  const Trajectory& ref = reference(3);
  const int substeps = static_cast<int>(std::lround(1e-3 / dt));
  JointVector q_end{};
  double err_max = 0.0, last_seconds = 0.0;
  for (auto _ : state) {
    const double t0 = thread_seconds();
    mj_resetData(m, mj.data());
    mjData* d = mj.data();
    err_max = 0.0;
    for (int n = 0; n < 5000; ++n) {
      const double t = n * 1e-3;
      d->qfrc_applied[1] = 10.0 * std::sin(t);  // sampled at the start of the 1 ms step
      for (int k = 0; k < substeps; ++k) mj_step(m, d);
      JointVector q{};
      for (int j = 0; j < 7; ++j) q[j] = d->qpos[j];
      err_max = std::max(err_max, max_abs_difference(q, ref.q[n + 1]));
      if (n == 4999) q_end = q;
    }
    last_seconds = thread_seconds() - t0;
    state.SetIterationTime(last_seconds);
  }
  state.SetLabel("motion2_10Nm_nolimits");
  state.counters["us_per_step"] = 1e6 * last_seconds / 5000;
  state.counters["rtf"] = 5.0 / last_seconds;
  state.counters["err_final"] = max_abs_difference(q_end, ref.final_q());
  state.counters["err_max"] = err_max;
}

#endif

void fmu_cases(benchmark::internal::Benchmark* b) {
  for (int motion : {1, 2}) {
    for (int rtol : {5, 6, 7, 8}) b->Args({motion, static_cast<int>(Solver::ck45_ros34pw2), rtol});
    for (int rtol : {6, 8}) b->Args({motion, static_cast<int>(Solver::ros34pw2), rtol});
    for (int rtol : {6, 8}) b->Args({motion, static_cast<int>(Solver::arkode_erk), rtol});
    for (int rtol : {6, 8}) b->Args({motion, static_cast<int>(Solver::cvode_bdf), rtol});
    b->Args({motion, static_cast<int>(Solver::cvode_adams), 8});
    b->Args({motion, static_cast<int>(Solver::arkode_dirk), 6});
    for (int h : {1000, 100}) b->Args({motion, static_cast<int>(Solver::rk4), h});
    b->Args({motion, static_cast<int>(Solver::euler), 10});
  }
  for (int rtol : {6, 7, 8}) b->Args({3, static_cast<int>(Solver::ck45_ros34pw2), rtol});
  for (int rtol : {6, 8}) b->Args({3, static_cast<int>(Solver::ros34pw2), rtol});
  for (int rtol : {6, 8}) b->Args({3, static_cast<int>(Solver::arkode_erk), rtol});
  b->Args({3, static_cast<int>(Solver::rk4), 1000});
  b->ArgNames({"case", "solver", "tol_or_step"});
}

BENCHMARK(Fmu)->Apply(fmu_cases)->UseManualTime()->Iterations(2)->Unit(benchmark::kMillisecond);
#if LWR_HAVE_MUJOCO
BENCHMARK(Mujoco_Rk4)->Arg(1000)->Arg(500)->Arg(250)->Arg(100)->UseManualTime()->Iterations(2)->Unit(benchmark::kMillisecond);
#endif

}  // namespace

BENCHMARK_MAIN();
