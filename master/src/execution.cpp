#include "master/execution.hpp"

#include <cmath>
#include <sstream>

#include "master/error.hpp"

namespace lwr::master {

TimeGrid::TimeGrid(const ExecutionSettings& s)
    : start_(s.start_time), stop_(s.stop_time), step_(s.step_size) {
  if (!std::isfinite(s.start_time) || !std::isfinite(s.stop_time)) {
    throw Error("start and stop time must be finite numbers");
  }
  if (!(s.step_size > 0.0) || !std::isfinite(s.step_size)) {
    throw Error("the step size must be a positive number");
  }
  if (s.stop_time < s.start_time) throw Error("the stop time is before the start time");
  const double ratio = (stop_ - start_) / step_;
  if (ratio > 1e12) throw Error("the step size is too small for the interval (over 1e12 steps)");
  const double nearest = std::round(ratio);
  // A ratio within rounding error of an integer means h divides the interval.
  if (std::abs(ratio - nearest) <= 1e-9 * std::max(1.0, ratio)) {
    steps_ = static_cast<std::size_t>(nearest);
    uniform_ = true;
  } else {
    steps_ = static_cast<std::size_t>(std::ceil(ratio));
    uniform_ = false;
  }
}

double TimeGrid::time(std::size_t n) const {
  if (n >= steps_) return stop_;
  return start_ + static_cast<double>(n) * step_;
}

double TimeGrid::step_length(std::size_t n) const {
  if (!uniform_ && n + 1 == steps_) return stop_ - time(n);
  return step_;
}

namespace {

std::string at_time(double t) {
  std::ostringstream out;
  out.precision(17);
  out << t;
  return out.str();
}

class Stepper {
 public:
  Stepper(Algorithm& algorithm, ExecutionHooks& hooks, int max_halvings)
      : algorithm_(algorithm), hooks_(hooks), max_halvings_(max_halvings) {
    for (Slave* s : algorithm.slaves()) {
      if (!s->can_save_state()) {
        why_not_ = "instance \"" + s->instance_name() + "\" cannot get and set its state";
        break;
      }
      if (!s->can_vary_step_size()) {
        why_not_ = "instance \"" + s->instance_name() + "\" cannot vary its step size";
        break;
      }
    }
  }

  std::size_t rejected() const { return rejected_; }

  /// Covers the part of the step from `begin` by `length` that starts at the dyadic fraction
  /// `offset` of it and is `fraction` of it long. Returns the slave that asked to end the
  /// simulation, if one did.
  std::optional<std::size_t> step(double begin, double length, double offset, double fraction,
                                  int depth) {
    const double time = begin + offset * length;
    const double size = fraction * length;
    const bool can_roll_back = why_not_.empty();
    if (can_roll_back) algorithm_.save_state();
    hooks_.apply_inputs(time);
    const auto refusal = algorithm_.step(time, size);
    if (!refusal) return std::nullopt;
    if (refusal->result == StepResult::terminated) return refusal->slave;
    const std::string who =
        "instance \"" + algorithm_.slaves()[refusal->slave]->instance_name() +
        "\" discarded the step from t=" + at_time(time) + " s by " + at_time(size) + " s";
    if (!can_roll_back) throw Error(who + "; cannot retry it because " + why_not_);
    if (depth >= max_halvings_) {
      throw Error(who + " after " + std::to_string(depth) + " halvings of the step; giving up");
    }
    ++rejected_;
    algorithm_.restore_state();
    if (auto who = step(begin, length, offset, fraction / 2, depth + 1)) return who;
    return step(begin, length, offset + fraction / 2, fraction / 2, depth + 1);
  }

 private:
  Algorithm& algorithm_;
  ExecutionHooks& hooks_;
  int max_halvings_;
  std::string why_not_;
  std::size_t rejected_ = 0;
};

}  // namespace

ExecutionResult execute(Algorithm& algorithm, const ExecutionSettings& settings,
                        ExecutionHooks& hooks) {
  const TimeGrid grid(settings);
  if (!grid.uniform()) {
    for (Slave* s : algorithm.slaves()) {
      if (!s->can_vary_step_size()) {
        throw Error("the step size " + at_time(settings.step_size) + " s does not divide the interval [" +
                    at_time(settings.start_time) + ", " + at_time(settings.stop_time) +
                    "] s and instance \"" + s->instance_name() +
                    "\" cannot take the shorter last step; choose a step size that divides it");
      }
    }
  }

  const double t0 = settings.start_time;
  for (Slave* s : algorithm.slaves()) s->setup_experiment(t0, settings.stop_time, settings.tolerance);
  for (Slave* s : algorithm.slaves()) s->enter_initialization_mode();
  hooks.apply_inputs(t0);
  algorithm.propagate();
  for (Slave* s : algorithm.slaves()) s->exit_initialization_mode();

  ExecutionResult result;
  hooks.record(t0);
  result.last_recorded_time = t0;

  Stepper stepper(algorithm, hooks, settings.max_step_halvings);
  try {
    for (std::size_t n = 0; n < grid.steps(); ++n) {
      if (hooks.stop_requested()) {
        result.status = ExecutionStatus::interrupted;
        result.message = "interrupted at t=" + at_time(grid.time(n)) + " s";
        break;
      }
      // Every step passes h itself, not t_{n+1} - t_n, which differs from h by rounding and
      // would make a fixed-step FMU see a varying step; only a shorter last step differs.
      const double length = grid.step_length(n);
      if (auto who = stepper.step(grid.time(n), length, 0.0, 1.0, 0)) {
        Slave& slave = *algorithm.slaves()[*who];
        const auto reached = slave.last_successful_time();
        result.message = "instance \"" + slave.instance_name() +
                         "\" ended the simulation in the step from t=" + at_time(grid.time(n)) +
                         " s" + (reached ? " at t=" + at_time(*reached) + " s" : std::string());
        // With one slave the values at the time it reached are consistent, so they are
        // recorded, as FMPy does; in a system the others may be elsewhere in the step.
        if (algorithm.slaves().size() == 1 && reached && *reached > grid.time(n)) {
          hooks.record(*reached);
          result.last_recorded_time = *reached;
        }
        break;
      }
      hooks.record(grid.time(n + 1));
      result.last_recorded_time = grid.time(n + 1);
      result.steps = n + 1;
      hooks.progress(static_cast<double>(n + 1) / static_cast<double>(grid.steps()));
    }
    if (result.status == ExecutionStatus::completed) {
      for (Slave* s : algorithm.slaves()) s->terminate();
    }
  } catch (const Error& e) {
    result.status = ExecutionStatus::failed;
    result.message = e.what();
  }
  result.rejected_steps = stepper.rejected();
  return result;
}

}  // namespace lwr::master
