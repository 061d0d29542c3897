// Driving the LwrArm FMU through its C API for the tests and benchmarks: the report's two
// motions, the benchmark settings, and a trajectory record.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "fmu_test_support.hpp"

namespace lwr::arm::testing {

using fmu::testing::FmuBinary;
using fmu::testing::FmuInstance;
using fmu::testing::ModelDescription;

constexpr int kJoints = 7;
using JointVector = std::array<double, kJoints>;

/// The FMU binary and its model description, loaded once per test program.
const FmuBinary& arm_binary();
const ModelDescription& arm_description();
std::string arm_resource_uri();

/// Joint torques [N.m] at time t [s].
using TorqueProfile = std::function<JointVector(double t)>;
/// Report 6.1, motion 1: 50 N.m for 1 s on joints 1, 3, 5, 7 in turn, then nothing (5 s).
JointVector motion1(double t);
/// Report 6.1, motion 2: 100 N.m sin(t) on joint 2 (scaled by `amplitude` / 100).
TorqueProfile motion2(double amplitude = 100.0);

/// Solver choices (the FMU's Solver enumeration).
enum class Solver { cvode_bdf = 0, cvode_adams = 1, arkode_erk = 2, arkode_dirk = 3, rk4 = 4, euler = 5, ros34pw2 = 6, ck45_ros34pw2 = 7 };

struct RunSettings {
  std::optional<Solver> solver;  ///< unset: the FMU's default
  std::optional<double> relative_tolerance;
  std::optional<double> absolute_tolerance;
  /// Joint-limit walls (stiffness [N.m/rad], damping [N.m.s/rad]); unset: the benchmark's
  /// 1e4 and 10 when benchmark_friction, else the FMU's defaults.
  std::optional<std::pair<double, double>> walls;
  std::optional<double> fixed_step;
  bool benchmark_friction = true;  ///< viscous 1 N.m.s/rad, no Coulomb, no Stribeck (the issue's benchmark settings)
  /// The robot description; the reference (box-approximated inertias) by default, which the
  /// tests' and benchmarks' figures were made with; empty: the FMU's default (the identified one).
  std::string robot_description = "kuka_lwr4plus.urdf";
  bool limits = true;              ///< walls of 1e4 N.m/rad and 10 N.m.s/rad
  JointVector q0{};
  JointVector qd0{};
  double step = 1e-3;
  double stop = 5.0;
};

struct Trajectory {
  std::vector<double> t;
  std::vector<JointVector> q, qd;
  fmi2Status status = fmi2OK;  ///< of the last doStep
  double t_end = 0.0;          ///< time reached
  long rhs_evaluations = 0;
  std::string log;
  const JointVector& final_q() const { return q.back(); }
};

/// Instantiates, sets up and initialises an arm FMU with these settings.
void configure(FmuInstance& arm, const RunSettings& settings);
/// Runs the torque profile (sampled at the start of each step) from a fresh instance.
Trajectory run(const TorqueProfile& torque, const RunSettings& settings, int record_every = 1);
double max_abs_difference(const JointVector& a, const JointVector& b);

}  // namespace lwr::arm::testing
