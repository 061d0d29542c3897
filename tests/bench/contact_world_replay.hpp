// The ContactWorld FMU replayed on a recorded run of the arm in contact: the arm's link poses
// and twists of every row of an arm_on_table result CSV go into the FMU through its C API, as
// the master passes them at a communication point (one fmi2SetReal of the 91 inputs, one
// fmi2GetReal of the 42 wrench outputs), and the wrenches that come back are compared with the
// ones the run recorded. Each row's contact outputs are a function of that row's link motions
// alone (the ContactWorld has no state) and the CSV holds every number in its shortest exact
// form, so an unchanged ContactWorld gives the recorded wrenches bit for bit.
//
// This isolates the ContactWorld's cost per call from the arm and the master, in the two
// regimes of the scenario: in free flight (before the first impact at 0.48 s) and resting on
// the table (the last half second).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace lwr::bench {

constexpr int kReplayBodies = 7;
constexpr int kInputsPerBody = 13;   ///< p[3], quat[4], w[3], v[3]
constexpr int kWrenchPerBody = 6;    ///< t[3], f[3]

/// The columns of an arm_on_table result that the ContactWorld reads and writes, per row.
struct ContactTrajectory {
  std::vector<double> time;
  /// body[k] inputs in the order of the FMU's value references (k = 1..7, p, quat, w, v).
  std::vector<std::array<double, kReplayBodies * kInputsPerBody>> inputs;
  /// body[k].t, body[k].f as recorded.
  std::vector<std::array<double, kReplayBodies * kWrenchPerBody>> wrenches;
  std::vector<double> max_penetration;  ///< contact.max_penetration [m]
  std::vector<int> contacts;            ///< contact.contacts
  std::vector<std::array<double, kReplayBodies>> q;  ///< arm.q[1..7] [rad]
};

/// Reads a result CSV of the arm_on_table system (instances "arm" and "contact"). Throws
/// std::runtime_error naming the file and what is missing.
ContactTrajectory read_contact_trajectory(const std::string& csv_path);

/// The contact law of arm_on_table.ssd (the FMU is configured with it before the replay).
struct ReplayContactLaw {
  double stiffness = 1e8;
  double exponent = 1.5;
  double damping = 2.0;
  double friction_coefficient = 0.5;
  double friction_velocity = 0.01;
};

struct ReplayResult {
  double seconds_per_call = 0.0;  ///< median over the repeats of the thread's CPU time per call
  std::vector<double> seconds_per_call_repeats;
  std::size_t calls = 0;          ///< rows per repeat
  double mean_contacts = 0.0;     ///< contact points per call, as the FMU reports them
  /// Largest difference from the recorded wrenches [N, N.m] and penetration [m], and the rows
  /// whose 42 wrenches are not all bit for bit the recorded ones.
  double max_wrench_difference = 0.0;
  double max_penetration_difference = 0.0;
  std::size_t rows_differing = 0;
};

/// Replays rows [first, last) of `trajectory` through the ContactWorld FMU unpacked in
/// `fmu_dir` (binaries/linux64/ContactWorld.so, resources/, modelDescription.xml), `repeats`
/// times, each repeat in a fresh instance. Throws std::runtime_error when the FMU refuses a call.
ReplayResult replay_contact_world(const std::string& fmu_dir, const ContactTrajectory& trajectory, std::size_t first,
                                  std::size_t last, int repeats, const ReplayContactLaw& law = {});

/// The first row at or after time t (trajectory.time.size() if none).
std::size_t row_at(const ContactTrajectory& trajectory, double t);

/// This thread's CPU time [s] (clock_gettime(CLOCK_THREAD_CPUTIME_ID)).
double thread_seconds();

double median(std::vector<double> values);

}  // namespace lwr::bench
