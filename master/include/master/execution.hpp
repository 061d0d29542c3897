#pragma once
// The time loop. Communication point n is t_n = t0 + n h, computed from the integer n every
// time (never by adding h), the last one being exactly the stop time; every step is passed h
// itself as its size, except a shorter last step when h does not divide the interval.
//
// When a slave discards a step (fmi2Discard) and every slave can save its state and vary its
// step size, all slaves go back to the start of the step and cover it in two halves, each of
// which may be halved again, at most `max_step_halvings` times; the sub-step times are
// t_n + k h / 2^m, exact in binary. Otherwise the run stops and says why.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "master/algorithm.hpp"

namespace lwr::master {

struct ExecutionSettings {
  double start_time = 0.0;  ///< [s]
  double stop_time = 1.0;   ///< [s]
  double step_size = 1e-3;  ///< communication step h [s]
  std::optional<double> tolerance;
  int max_step_halvings = 10;
};

/// What the execution calls out to at its points in time.
class ExecutionHooks {
 public:
  virtual ~ExecutionHooks() = default;
  /// Before every (sub-)step and in initialization mode: set the inputs read from files.
  virtual void apply_inputs(double /*time*/) {}
  /// At t0 after initialization and at every communication point.
  virtual void record(double /*time*/) {}
  /// Polled once per communication step; true stops the run cleanly (SIGINT).
  virtual bool stop_requested() { return false; }
  /// The fraction of the interval done, in [0, 1].
  virtual void progress(double /*fraction*/) {}
};

enum class ExecutionStatus { completed, failed, interrupted };

struct ExecutionResult {
  ExecutionStatus status = ExecutionStatus::completed;
  /// the last communication point that was recorded [s]; empty if none was
  std::optional<double> last_recorded_time;
  /// why the run did not complete, or which slave ended it early
  std::string message;
  std::size_t steps = 0;
  /// steps that were rolled back and retried in halves
  std::size_t rejected_steps = 0;
};

/// Number of communication steps and the time of point n for the settings. Throws Error on a
/// non-positive step or a stop time before the start time.
class TimeGrid {
 public:
  explicit TimeGrid(const ExecutionSettings& settings);
  std::size_t steps() const { return steps_; }
  /// t_n [s]
  double time(std::size_t n) const;
  /// whether every step has the same length h
  bool uniform() const { return uniform_; }
  /// the communicationStepSize of step n [s]: h, or what is left to the stop time in the
  /// shorter last step
  double step_length(std::size_t n) const;

 private:
  double start_;
  double stop_;
  double step_;
  std::size_t steps_;
  bool uniform_;
};

/// Sets up, initializes and steps the algorithm's slaves from start to stop time, then
/// terminates them. Errors after the first recorded row do not throw: they end the run with
/// status failed and a message, so that the caller can say how far the output goes.
ExecutionResult execute(Algorithm& algorithm, const ExecutionSettings& settings,
                        ExecutionHooks& hooks);

}  // namespace lwr::master
