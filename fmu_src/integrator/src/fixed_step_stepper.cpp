// Classical RK4 and explicit Euler with a fixed step, written out here rather than run through
// ERKStep's fixed-step mode: ARKODE has no classical RK4 table in 6.4, and its per-step
// machinery (error weights, Hermite interpolant, the extra right-hand side at the end of each
// step) is pure overhead for a method without error control. Nothing carries over from one
// step to the next but x, so an input jump needs no special handling.
#include <cmath>

#include "stepper.h"

namespace lwr::integrator {
namespace {

class FixedStepStepper final : public Stepper {
 public:
  FixedStepStepper(RhsAdapter& rhs, const Settings& settings)
      : rhs_(rhs),
        rk4_(settings.method == Method::rk4),
        fixed_step_(settings.fixed_step),
        max_steps_(settings.max_steps_per_advance) {
    const int n = rhs.size();
    k1_.resize(n);
    k2_.resize(n);
    k3_.resize(n);
    k4_.resize(n);
    stage_.resize(n);
  }

  StepOutcome advance(double t, double t_out, double /*step_hint*/, bool /*restart*/,
                      double* x_data, MessageBuffer& message) override {
    Eigen::Map<Eigen::VectorXd> x(x_data, rhs_.size());
    StepOutcome outcome;
    outcome.t_reached = t;

    // Equal steps that end on t_out. The margin keeps a span that is a whole number of fixed
    // steps up to roundoff from gaining a step: t_out - t loses digits as t grows (at t = 100 s,
    // a 1 ms span is 0.0010000000000047748 s); a step 1e-6 longer than asked is harmless.
    const double span = t_out - t;
    const double whole_steps = std::ceil(span / fixed_step_ * (1.0 - 1e-6));
    if (whole_steps > static_cast<double>(max_steps_)) {
      outcome.failure = Failure::too_much_work;
      message.set("advancing %.17g s with steps of %.17g s needs %.0f steps, more than the %ld "
                  "allowed per advance",
                  span, fixed_step_, whole_steps, max_steps_);
      return outcome;
    }
    const long steps = whole_steps < 1.0 ? 1 : static_cast<long>(whole_steps);
    const double h_nominal = span / static_cast<double>(steps);

    for (long k = 0; k < steps; ++k) {
      // Times from the step counter, never by accumulation, and the last one is t_out itself.
      const double t_k = t + static_cast<double>(k) * h_nominal;
      const double t_next = (k + 1 == steps) ? t_out : t + static_cast<double>(k + 1) * h_nominal;
      const int status = rk4_ ? rk4_step(t_k, t_next, x) : euler_step(t_k, t_next, x);
      if (status != 0) {
        outcome.failure = Failure::rhs_failed;
        message.set("%s", status > 0 ? "the right-hand side failed and a fixed-step method "
                                       "cannot retry with a smaller step"
                                     : "the right-hand side failed unrecoverably");
        return outcome;
      }
      if (!stage_.allFinite()) {
        outcome.failure = Failure::non_finite_state;
        message.set("the step from t = %.17g s gave a non-finite state (step too large for "
                    "the dynamics?)",
                    t_k);
        return outcome;
      }
      x = stage_;
      outcome.t_reached = t_next;
      ++outcome.steps;
    }
    return outcome;
  }

 private:
  // Each step leaves its result in stage_ so that x stays the last good state on a failure.
  // The last stage is evaluated at t_next itself, so that the system never sees a time past
  // t_out (t + h may round above it).
  int euler_step(double t, double t_next, const Eigen::Map<Eigen::VectorXd>& x) {
    const double h = t_next - t;
    if (int status = rhs_.derivatives(t, x.data(), k1_.data())) return status;
    stage_ = x + h * k1_;
    return 0;
  }

  int rk4_step(double t, double t_next, const Eigen::Map<Eigen::VectorXd>& x) {
    const double h = t_next - t;
    if (int status = rhs_.derivatives(t, x.data(), k1_.data())) return status;
    stage_ = x + (0.5 * h) * k1_;
    if (int status = rhs_.derivatives(t + 0.5 * h, stage_.data(), k2_.data())) return status;
    stage_ = x + (0.5 * h) * k2_;
    if (int status = rhs_.derivatives(t + 0.5 * h, stage_.data(), k3_.data())) return status;
    stage_ = x + h * k3_;
    if (int status = rhs_.derivatives(t_next, stage_.data(), k4_.data())) return status;
    stage_ = x + (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
    return 0;
  }

  RhsAdapter& rhs_;
  bool rk4_;
  double fixed_step_;
  long max_steps_;
  Eigen::VectorXd k1_, k2_, k3_, k4_, stage_;
};

}  // namespace

std::unique_ptr<Stepper> make_fixed_step_stepper(RhsAdapter& rhs, const Settings& settings) {
  return std::make_unique<FixedStepStepper>(rhs, settings);
}

}  // namespace lwr::integrator
