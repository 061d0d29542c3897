#include "arm_runner.hpp"

#include <cmath>
#include <stdexcept>

namespace lwr::arm::testing {

const FmuBinary& arm_binary() {
  static const FmuBinary binary(LWR_FMU_BINARY_LwrArm);
  return binary;
}

const ModelDescription& arm_description() {
  static const ModelDescription md = fmu::testing::read_model_description(LWR_FMU_MODEL_DESCRIPTION_LwrArm);
  return md;
}

std::string arm_resource_uri() { return fmu::testing::file_uri(std::string(LWR_FMU_DIR_LwrArm) + "/resources"); }

JointVector motion1(double t) {
  JointVector tau{};
  const int segment = static_cast<int>(std::floor(t));
  if (segment >= 0 && segment < 4) tau[2 * segment] = 50.0;
  return tau;
}

TorqueProfile motion2(double amplitude) {
  return [amplitude](double t) {
    JointVector tau{};
    tau[1] = amplitude * std::sin(t);
    return tau;
  };
}

static std::string indexed(const char* name, int i) { return std::string(name) + "[" + std::to_string(i) + "]"; }

void configure(FmuInstance& arm, const RunSettings& s) {
  const ModelDescription& md = arm_description();
  if (!arm.component()) throw std::runtime_error("instantiation failed: " + arm.log_text());
  auto check = [&](fmi2Status status, const std::string& what) {
    if (status != fmi2OK) throw std::runtime_error(what + " failed: " + arm.log_text());
  };
  if (s.solver) check(arm.set_integer(md.vr("solver"), static_cast<int>(*s.solver)), "solver");
  if (s.relative_tolerance) check(arm.set_real(md.vr("relative_tolerance"), *s.relative_tolerance), "rtol");
  if (s.absolute_tolerance) check(arm.set_real(md.vr("absolute_tolerance"), *s.absolute_tolerance), "atol");
  if (s.fixed_step) check(arm.set_real(md.vr("fixed_step"), *s.fixed_step), "fixed_step");
  if (!s.robot_description.empty())
    check(arm.set_string(md.vr("robot_description"), s.robot_description.c_str()), "robot_description");
  for (int j = 1; j <= kJoints; ++j) {
    if (s.benchmark_friction) {
      check(arm.set_real(md.vr(indexed("damping", j)), 1.0), "damping");
      check(arm.set_real(md.vr(indexed("coulomb", j)), 0.0), "coulomb");
      check(arm.set_real(md.vr(indexed("stribeck", j)), 0.0), "stribeck");
    }
    check(arm.set_real(md.vr(indexed("q", j)), s.q0[j - 1]), "q0");
    check(arm.set_real(md.vr(indexed("qd", j)), s.qd0[j - 1]), "qd0");
  }
  check(arm.set_integer(md.vr("limits_enabled"), s.limits ? 1 : 0), "limits");
  std::optional<std::pair<double, double>> walls = s.walls;
  if (!walls && s.benchmark_friction) walls = std::make_pair(1e4, 10.0);
  if (walls) {
    check(arm.set_real(md.vr("limit_stiffness"), walls->first), "limit_stiffness");
    check(arm.set_real(md.vr("limit_damping"), walls->second), "limit_damping");
  }
  check(arm.initialize(0.0), "initialisation");
}

Trajectory run(const TorqueProfile& torque, const RunSettings& s, int record_every) {
  FmuInstance arm(arm_binary(), arm_description().guid, arm_resource_uri());
  // Record why a step was refused (without the per-step solver lines of logAll).
  const fmi2String categories[] = {"logStatusDiscard", "logStatusError", "logStatusWarning"};
  if (arm.component()) arm.fmu().fmi2SetDebugLogging(arm.component(), fmi2True, 3, categories);
  configure(arm, s);
  const ModelDescription& md = arm_description();
  std::vector<fmi2ValueReference> tau_vr, q_vr, qd_vr;
  for (int j = 1; j <= kJoints; ++j) {
    tau_vr.push_back(md.vr(indexed("tau", j)));
    q_vr.push_back(md.vr(indexed("q", j)));
    qd_vr.push_back(md.vr(indexed("qd", j)));
  }
  const fmi2ValueReference rhs_vr = md.vr("rhs_evaluations");
  const long steps = std::lround(s.stop / s.step);
  Trajectory out;
  // The record grows without reallocating: its copies are the harness's cost, not the FMU's.
  const std::size_t rows = static_cast<std::size_t>(steps / record_every + 2);
  out.t.reserve(rows);
  out.q.reserve(rows);
  out.qd.reserve(rows);
  auto record = [&](double t) {
    JointVector q{}, qd{};
    arm.fmu().fmi2GetReal(arm.component(), q_vr.data(), kJoints, q.data());
    arm.fmu().fmi2GetReal(arm.component(), qd_vr.data(), kJoints, qd.data());
    out.t.push_back(t);
    out.q.push_back(q);
    out.qd.push_back(qd);
  };
  record(0.0);
  for (long n = 0; n < steps; ++n) {
    const double t = n * s.step;  // t_n = n h, never accumulated
    const JointVector tau = torque(t);
    arm.fmu().fmi2SetReal(arm.component(), tau_vr.data(), kJoints, tau.data());
    out.status = arm.do_step(t, s.step);
    if (out.status != fmi2OK) {
      fmi2Real reached = t;
      arm.fmu().fmi2GetRealStatus(arm.component(), fmi2LastSuccessfulTime, &reached);
      out.t_end = reached;
      record(reached);
      break;
    }
    out.rhs_evaluations += arm.integer(rhs_vr);
    out.t_end = (n + 1) * s.step;
    if ((n + 1) % record_every == 0 || n + 1 == steps) record(out.t_end);
  }
  out.log = arm.log_text();
  return out;
}

double max_abs_difference(const JointVector& a, const JointVector& b) {
  double m = 0.0;
  for (int j = 0; j < kJoints; ++j) m = std::max(m, std::abs(a[j] - b[j]));
  return m;
}

}  // namespace lwr::arm::testing
