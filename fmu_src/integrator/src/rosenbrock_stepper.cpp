// ROS34PW2, an adaptive Rosenbrock-W method, written out here: SUNDIALS 6.4 has no Rosenbrock
// methods, and what this project needs from one is exactly what a W-method offers.
//
// Why a W-method. The arm's stiffness is local and known in closed form: the regularised
// Coulomb friction of a light wrist joint (0.3 N.m over 0.05 rad/s on 0.0004 kg.m^2 is a
// decay rate of 15,000 1/s), the joint-limit walls, the contact springs and dampers. An
// explicit method must follow those with steps of a few hundredths of a millisecond; an
// implicit one (BDF, DIRK) pays Newton iterations with a dense finite-difference Jacobian. A
// Rosenbrock method replaces the Newton iteration by one linear solve per stage, and a *W*-method
// keeps its order for any matrix W in place of the Jacobian: the system may hand over only the
// stiff part it knows (OdeSystem::set_jacobian_point / factor / solve), in its own structure
// (the arm solves a 7 x 7 system with its mass matrix instead of a 14 x 14 LU). Where nothing is
// stiff W may be almost zero, and the method is then an explicit Runge-Kutta method of order 3.
//
// The method (Rang and Angermann, BIT 45, 2005): four stages, order 3 for any W, an embedded
// solution of order 2 for the error estimate, L-stable and stiffly accurate (the last stage is
// the solution, so a stiff mode is damped to zero, not reflected). Coefficients from that paper
// in the form of Hairer and Wanner (IV.7.4),
//   (I - gamma h W) k_i = h f(x + sum_j alpha_ij k_j) + gamma h W sum_j gamma_ij k_j / gamma,
// here rewritten with u_i = sum_j Gamma_ij k_j so that no product with W is needed:
//   (I - gamma h W) u_i = gamma h f(x + sum_j a_ij u_j) + gamma sum_j c_ij u_j,
//   x_new = x + sum_i m_i u_i,   error = sum_i (m_i - mhat_i) u_i,
// with A = alpha Gamma^-1, C = diag(1/gamma) - Gamma^-1, m = b Gamma^-1 (computed below from the
// published alpha, Gamma, b, bhat). Time enters the stages as t + c_i h; a W-method stays of
// order 3 without the df/dt term of a Rosenbrock method (leaving it out is one more
// approximation of the Jacobian of the autonomous form).
//
// Switching (ck45_ros34pw2). Order 3 costs accuracy where nothing is stiff: on the arm in free
// motion an explicit method of order 5 ends 1e-4 times closer to the reference for the same
// cost. So the switching method takes Cash-Karp 4(5) steps (six right-hand sides, the 5th-order
// solution propagated) while the step the accuracy allows is well inside the explicit method's
// stability limit, and ROS34PW2 steps where it is not: before each step it compares h times the
// system's estimate of its stiffest rate (OdeSystem::stiff_rate) with the explicit method's
// stability bound (|h lambda| <= 3.7 on the negative real axis, 3.66 at 135 degrees), switching
// to the implicit step above 0.8 of it and back below 0.4 of it (hysteresis, so that a step
// near the bound does not alternate). A system without an estimate gets one from the
// explicit stages (|f(s6) - f(s5)| / |s6 - s5|, which the stiff mode dominates exactly when it
// limits the step), and tries explicit steps again after 20 implicit ones.
//
// Step size. The step the controller proposes after the last step of an advance is the hint
// of the next one: it is carried across communication points (the inputs jump there, but
// nothing else of the method is carried over, since every step starts from f(t, x) afresh).
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "stepper.h"

namespace lwr::integrator {
namespace {

constexpr int kStages = 4;

/// The method in the transformed form above.
struct Tableau {
  double gamma;
  std::array<std::array<double, kStages>, kStages> a{};  // strictly lower
  std::array<std::array<double, kStages>, kStages> c{};  // strictly lower
  std::array<double, kStages> time{};                     // c_i = sum_j alpha_ij
  std::array<double, kStages> m{};
  std::array<double, kStages> error{};  // m - mhat
};

/// ROS34PW2 from (alpha, Gamma, b, bhat) as published.
Tableau ros34pw2() {
  const double g = 0.43586652150845900;
  double alpha[kStages][kStages] = {{0, 0, 0, 0},
                                     {0.87173304301691801, 0, 0, 0},
                                     {0.84457060015369423, -0.11299064236484185, 0, 0},
                                     {0, 0, 1, 0}};
  double Gamma[kStages][kStages] = {{g, 0, 0, 0},
                                     {-0.87173304301691801, g, 0, 0},
                                     {-0.90338057013044082, 0.054180672388095326, g, 0},
                                     {0.24212380706095346, -1.2232505839045147, 0.54526025533510214, g}};
  const double b[kStages] = {0.24212380706095346, -1.2232505839045147, 1.54526025533510214, g};
  const double bhat[kStages] = {0.37810903145819369, -0.096042292212423178, 0.5, 0.21793326075422950};

  Eigen::Matrix4d alpha_m, Gamma_m;
  for (int i = 0; i < kStages; ++i)
    for (int j = 0; j < kStages; ++j) {
      alpha_m(i, j) = alpha[i][j];
      Gamma_m(i, j) = Gamma[i][j];
    }
  const Eigen::Matrix4d Gamma_inverse = Gamma_m.inverse();
  const Eigen::Matrix4d A = alpha_m * Gamma_inverse;
  const Eigen::Matrix4d C = Eigen::Matrix4d::Identity() / g - Gamma_inverse;
  const Eigen::RowVector4d m = Eigen::Map<const Eigen::RowVector4d>(b) * Gamma_inverse;
  const Eigen::RowVector4d mhat = Eigen::Map<const Eigen::RowVector4d>(bhat) * Gamma_inverse;

  Tableau t;
  t.gamma = g;
  for (int i = 0; i < kStages; ++i) {
    for (int j = 0; j < i; ++j) {
      t.a[i][j] = A(i, j);
      t.c[i][j] = C(i, j);
      t.time[i] += alpha[i][j];
    }
    t.m[i] = m(i);
    t.error[i] = m(i) - mhat(i);
  }
  return t;
}

/// Cash-Karp 4(5): Cash and Karp, ACM TOMS 16, 1990.
struct ExplicitTableau {
  static constexpr int kStages = 6;
  double a[kStages][kStages] = {
      {0, 0, 0, 0, 0, 0},
      {1.0 / 5, 0, 0, 0, 0, 0},
      {3.0 / 40, 9.0 / 40, 0, 0, 0, 0},
      {3.0 / 10, -9.0 / 10, 6.0 / 5, 0, 0, 0},
      {-11.0 / 54, 5.0 / 2, -70.0 / 27, 35.0 / 27, 0, 0},
      {1631.0 / 55296, 175.0 / 512, 575.0 / 13824, 44275.0 / 110592, 253.0 / 4096, 0}};
  double time[kStages] = {0, 1.0 / 5, 3.0 / 10, 3.0 / 5, 1, 7.0 / 8};
  double b[kStages] = {37.0 / 378, 0, 250.0 / 621, 125.0 / 594, 0, 512.0 / 1771};  // order 5
  double error[kStages] = {37.0 / 378 - 2825.0 / 27648, 0, 250.0 / 621 - 18575.0 / 48384,
                           125.0 / 594 - 13525.0 / 55296, -277.0 / 14336, 512.0 / 1771 - 0.25};
};

/// Where the switching method goes implicit: |h lambda| of the explicit method's stability
/// bound (3.7 on the real axis), and the fractions of it at which it switches.
constexpr double kExplicitBound = 3.7;
constexpr double kToImplicit = 0.8;
constexpr double kToExplicit = 0.4;
constexpr int kRetryExplicitAfter = 20;  ///< implicit steps, when the system gives no rate

enum Phase : int { explicit_steps = 0, implicit_steps = 1 };

/// Event location: a crossing within the first or the last 1 % of a step is taken as at its
/// start or end (one at the start is a state resting on the switching surface, which would
/// otherwise be located again at every step); the step
/// to a located crossing goes 0.1 % beyond the secant's estimate (so that it lands past it, not
/// just before, which would leave a sliver to cross); at most 4 retakes per crossing.
constexpr double kAcceptCrossing = 0.99;
constexpr double kCrossingMargin = 1e-3;
constexpr int kMaxEventIterations = 4;

/// The span left to t_out is covered in the fewest equal steps no longer than this times the
/// proposed step: the proposal carries a safety factor of 0.9, so a step 10 % longer than it
/// still passes the error test most of the time, and one step instead of two per advance is
/// worth an occasional rejection.
constexpr double kStretch = 1.1;

class RosenbrockStepper final : public Stepper {
 public:
  RosenbrockStepper(RhsAdapter& rhs, const Settings& settings, bool switching)
      : rhs_(rhs),
        switching_(switching),
        phase_(switching ? explicit_steps : implicit_steps),
        tableau_(ros34pw2()),
        relative_tolerance_(settings.relative_tolerance),
        absolute_tolerance_(settings.absolute_tolerance),
        max_step_(settings.max_step),
        max_steps_(settings.max_steps_per_advance),
        n_(rhs.size()),
        events_(rhs.switching_function_count()) {
    g0_.resize(events_);
    g1_.resize(events_);
    for (auto& u : u_) u.resize(n_);
    for (auto& k : k_) k.resize(n_);
    f0_.resize(n_);
    stage_.resize(n_);
    previous_stage_.resize(n_);
    x_new_.resize(n_);
    error_.resize(n_);
    if (!rhs.provides_linear_solve()) {
      J_.resize(n_, n_);
      W_.resize(n_, n_);
      lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(n_);
      work_.resize(n_);
    }
  }

  int phase() const override { return switching_ ? phase_ : 0; }
  void set_phase(int phase) override {
    if (switching_) phase_ = phase == implicit_steps ? implicit_steps : explicit_steps;
    implicit_in_a_row_ = 0;
  }

  StepOutcome advance(double t, double t_out, double step_hint, bool /*restart*/, double* x_data,
                      MessageBuffer& message) override {
    Eigen::Map<Eigen::VectorXd> x(x_data, n_);
    StepOutcome outcome;
    outcome.t_reached = t;

    // f(t, x) is the first stage of every step from (t, x), the rejected ones included.
    if (int status = rhs_.derivatives(t, x.data(), f0_.data())) return fail(outcome, status, message, t);
    double rate = switching_ ? rhs_.stiff_rate(t, x.data()) : -1.0;
    double h = step_hint > 0.0 ? step_hint : initial_step(t, t_out, x, message);
    if (h <= 0.0) return fail(outcome, 1, message, t);
    if (max_step_ > 0.0) h = std::min(h, max_step_);

    bool jacobian_current = false;
    bool rejected_here = false;  // a rejection since the last accepted step: no growth after it
    double h_proposed = h;
    // Switching functions: their signs at (t, x); a step across a change is cut at the crossing.
    if (events_ > 0) {
      if (int status = rhs_.switching_functions(t, x.data(), g0_.data())) return fail(outcome, status, message, t);
    }
    double forced_step = 0.0;  // the next attempt ends at a located crossing
    double step_before_event = 0.0;
    int event_iterations = 0;
    while (t < t_out) {
      if (outcome.steps + outcome.error_test_failures >= max_steps_) {
        outcome.failure = Failure::too_much_work;
        message.set("%ld steps and rejections before reaching t = %.17g s (max_steps %ld)",
                    outcome.steps + outcome.error_test_failures, t_out, max_steps_);
        return outcome;
      }
      // What is left to t_out is covered in equal steps no longer than h: a step cut short at
      // t_out would leave a sliver whose small error makes the controller propose a step too
      // long for the next advance (one rejection per communication step, measured).
      const double remaining = t_out - t;
      const double pieces = std::ceil(remaining / (kStretch * h) * (1.0 - 1e-4));
      bool last = pieces <= 1.0;
      double h_step = last ? remaining : remaining / pieces;
      if (forced_step > 0.0 && forced_step < h_step) {
        h_step = forced_step;
        last = false;
      }
      const double t_next = last ? t_out : t + h_step;

      if (switching_) choose_phase(rate, h_step);
      const bool implicit = phase_ == implicit_steps;
      if (implicit && !jacobian_current) {
        if (int status = set_jacobian_point(t, x)) return fail(outcome, status, message, t);
        jacobian_current = true;
        ++outcome.jacobian_evaluations;
      }
      const int status = implicit ? step(t, h_step, x) : explicit_step(t, h_step, x, rate < 0.0);
      double norm = std::numeric_limits<double>::infinity();
      if (status < 0) return fail(outcome, status, message, t);
      if (status == 0) norm = error_norm(x);

      if (norm <= 1.0 && events_ > 0) {
        if (int s = rhs_.switching_functions(t_next, x_new_.data(), g1_.data())) return fail(outcome, s, message, t);
        const double crossing = earliest_crossing();
        if (crossing < kAcceptCrossing && crossing > 1.0 - kAcceptCrossing && event_iterations < kMaxEventIterations) {
          // Located by the secant of g: the step is retaken to end just past the crossing, so
          // that the discontinuity of f falls between two steps, not inside one (inside, the
          // error control would shrink the step around it: up to 180 right-hand sides for one
          // wall impact of the arm, measured).
          if (event_iterations == 0) step_before_event = h_step;
          forced_step = crossing * h_step * (1.0 + kCrossingMargin);
          ++event_iterations;
          ++outcome.error_test_failures;
          continue;
        }
      }
      if (norm <= 1.0) {
        x = x_new_;
        t = t_next;
        if (events_ > 0) std::swap(g0_, g1_);
        const bool after_event = event_iterations > 0;
        event_iterations = 0;
        forced_step = 0.0;
        outcome.t_reached = t;
        ++outcome.steps;
        if (implicit) {
          ++outcome.stiff_steps;
          ++implicit_in_a_row_;
        } else {
          implicit_in_a_row_ = 0;
        }
        jacobian_current = false;
        // I-controller on the embedded estimate (order 2 implicit, 4 explicit), growth at most
        // 5x and none right after a rejection.
        const double growth = norm > 0.0 ? 0.9 * std::pow(norm, implicit ? -1.0 / 3.0 : -1.0 / 5.0) : 5.0;
        h_proposed = h_step * std::clamp(growth, 0.2, rejected_here ? 1.0 : 5.0);
        // Past a crossing, the step the controller chose before it (the next one decides).
        if (after_event) h_proposed = std::max(h_proposed, step_before_event);
        if (max_step_ > 0.0) h_proposed = std::min(h_proposed, max_step_);
        h = h_proposed;
        rejected_here = false;
        if (t < t_out) {
          if (int s = rhs_.derivatives(t, x.data(), f0_.data())) return fail(outcome, s, message, t);
          if (switching_) rate = rhs_.stiff_rate(t, x.data());
        }
        continue;
      }
      // Rejected: the error test failed, or a stage was unusable (a recoverable failure of the
      // system, a non-finite value), which a shorter step may cure.
      ++outcome.error_test_failures;
      rejected_here = true;
      forced_step = 0.0;
      h = status == 0 && std::isfinite(norm)
              ? h_step * std::max(0.2, 0.9 * std::pow(norm, implicit ? -1.0 / 3.0 : -1.0 / 5.0))
              : 0.25 * h_step;
      if (h < 16.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t))) {
        outcome.failure = Failure::step_size_too_small;
        message.set("the step fell to %.3g s at t = %.17g s (error test failures down to roundoff)", h, t);
        return outcome;
      }
    }
    outcome.next_step_hint = h_proposed;
    return outcome;
  }

 private:
  /// One step of h from (t, x) into x_new_ and error_. 0: done; > 0: a stage failed
  /// recoverably or went non-finite; < 0: unrecoverable.
  int step(double t, double h, const Eigen::Ref<const Eigen::VectorXd>& x) {
    const Tableau& T = tableau_;
    const double gamma_h = T.gamma * h;
    if (int status = factor(gamma_h)) return status;
    for (int i = 0; i < kStages; ++i) {
      Eigen::VectorXd& u = u_[i];
      if (i == 0) {
        u = gamma_h * f0_;
      } else {
        stage_ = x;
        for (int j = 0; j < i; ++j) stage_ += T.a[i][j] * u_[j];
        if (!stage_.allFinite()) return 1;
        if (int status = rhs_.derivatives(t + T.time[i] * h, stage_.data(), u.data())) return status;
        u *= gamma_h;
        for (int j = 0; j < i; ++j) u += (T.gamma * T.c[i][j]) * u_[j];
      }
      if (int status = solve(u)) return status;
    }
    x_new_ = x;
    error_.setZero();
    for (int i = 0; i < kStages; ++i) {
      x_new_ += T.m[i] * u_[i];
      error_ += T.error[i] * u_[i];
    }
    return x_new_.allFinite() ? 0 : 1;
  }

  /// The first crossing of a switching function within the step just taken, as the fraction
  /// of the step where the line through g(start) and g(end) is zero; 1 when none changed sign.
  double earliest_crossing() const {
    double first = 1.0;
    for (int i = 0; i < events_; ++i) {
      const double a = g0_[i], b = g1_[i];
      if ((a > 0.0) == (b > 0.0)) continue;
      const double fraction = a / (a - b);
      if (fraction < first) first = std::max(0.0, fraction);
    }
    return first;
  }

  /// Before a step of h: the phase for it, from the stiff rate of the system at the step's
  /// start (negative: unknown, then the explicit stages' estimate).
  void choose_phase(double rate, double h) {
    const bool known = rate >= 0.0;
    const double r = known ? rate : stage_rate_;
    if (phase_ == explicit_steps) {
      if (r * h > kToImplicit * kExplicitBound) {
        phase_ = implicit_steps;
        implicit_in_a_row_ = 0;
      }
    } else if (known ? r * h < kToExplicit * kExplicitBound : implicit_in_a_row_ >= kRetryExplicitAfter) {
      phase_ = explicit_steps;
    }
  }

  /// One Cash-Karp step of h from (t, x) into x_new_ and error_; 0, > 0 or < 0 as step().
  /// With estimate_rate (the system gave no stiff rate), also the stages' estimate of it.
  ///
  /// Each combination of stages is one expression, one pass over the state (Eigen adds its
  /// terms left to right: the same sums, bit for bit, as one vector operation per term).
  int explicit_step(double t, double h, const Eigen::Ref<const Eigen::VectorXd>& x, bool estimate_rate) {
    const ExplicitTableau& T = explicit_;
    const auto& k = k_;
    auto c = [&](int i, int j) { return h * T.a[i][j]; };
    k_[0] = f0_;
    for (int i = 1; i < ExplicitTableau::kStages; ++i) {
      switch (i) {
        case 1: stage_ = x + c(1, 0) * k[0]; break;
        case 2: stage_ = x + c(2, 0) * k[0] + c(2, 1) * k[1]; break;
        case 3: stage_ = x + c(3, 0) * k[0] + c(3, 1) * k[1] + c(3, 2) * k[2]; break;
        case 4: stage_ = x + c(4, 0) * k[0] + c(4, 1) * k[1] + c(4, 2) * k[2] + c(4, 3) * k[3]; break;
        default:
          // The stiff-rate estimate below needs stage 5 (only when the system gives no rate).
          if (estimate_rate) previous_stage_ = stage_;
          stage_ = x + c(5, 0) * k[0] + c(5, 1) * k[1] + c(5, 2) * k[2] + c(5, 3) * k[3] + c(5, 4) * k[4];
      }
      if (!stage_.allFinite()) return 1;
      if (int status = rhs_.derivatives(t + T.time[i] * h, stage_.data(), k_[i].data())) return status;
    }
    if (estimate_rate) {
      // |f(s6) - f(s5)| / |s6 - s5|: a lower bound of the largest rate, and close to it when
      // the stiff mode limits the step (it then dominates the difference).
      const double distance = (stage_ - previous_stage_).norm();
      if (distance > 0.0) stage_rate_ = (k_[5] - k_[4]).norm() / distance;
    }
    // b_1 = b_4 = 0 and error_1 = 0 (the tableau's zeros, left out).
    x_new_ = x + (h * T.b[0]) * k[0] + (h * T.b[2]) * k[2] + (h * T.b[3]) * k[3] + (h * T.b[5]) * k[5];
    error_ = (h * T.error[0]) * k[0] + (h * T.error[2]) * k[2] + (h * T.error[3]) * k[3] + (h * T.error[4]) * k[4] +
             (h * T.error[5]) * k[5];
    return x_new_.allFinite() ? 0 : 1;
  }

  /// Weighted RMS of error_, with weights from the larger of |x| and |x_new|, as SUNDIALS does.
  double error_norm(const Eigen::Ref<const Eigen::VectorXd>& x) const {
    double sum = 0.0;
    for (int i = 0; i < n_; ++i) {
      const double scale = absolute_tolerance_ + relative_tolerance_ * std::max(std::abs(x[i]), std::abs(x_new_[i]));
      const double e = error_[i] / scale;
      sum += e * e;
    }
    return std::sqrt(sum / n_);
  }

  /// Hairer and Wanner's starting step (II.4): a step after which an explicit Euler step's
  /// change of f would be about the tolerance, at most 100 times 1 % of |x| / |f|. One rhs.
  double initial_step(double t, double t_out, const Eigen::Ref<const Eigen::VectorXd>& x, MessageBuffer& message) {
    double d0 = 0.0, d1 = 0.0;
    for (int i = 0; i < n_; ++i) {
      const double scale = absolute_tolerance_ + relative_tolerance_ * std::abs(x[i]);
      d0 += (x[i] / scale) * (x[i] / scale);
      d1 += (f0_[i] / scale) * (f0_[i] / scale);
    }
    d0 = std::sqrt(d0 / n_);
    d1 = std::sqrt(d1 / n_);
    const double span = t_out - t;
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    h0 = std::min(h0, span);
    stage_ = x + h0 * f0_;
    if (int status = rhs_.derivatives(t + h0, stage_.data(), x_new_.data())) {
      message.set("the right-hand side failed while the first step was estimated");
      return status > 0 ? 0.01 * h0 : -1.0;
    }
    double d2 = 0.0;
    for (int i = 0; i < n_; ++i) {
      const double scale = absolute_tolerance_ + relative_tolerance_ * std::abs(x[i]);
      const double e = (x_new_[i] - f0_[i]) / scale;
      d2 += e * e;
    }
    d2 = std::sqrt(d2 / n_) / h0;
    const double d = std::max(d1, d2);
    const double h1 = d <= 1e-15 ? std::max(1e-6, 1e-3 * h0) : std::pow(0.01 / d, 1.0 / 3.0);
    return std::min({100.0 * h0, h1, span});
  }

  int set_jacobian_point(double t, const Eigen::Ref<const Eigen::VectorXd>& x) {
    if (rhs_.provides_linear_solve()) return rhs_.set_jacobian_point(t, x.data());
    jacobian_time_ = t;
    return rhs_.jacobian(t, x.data(), f0_.data(), J_.data(), work_.data());
  }

  int factor(double gamma_h) {
    if (rhs_.provides_linear_solve()) return rhs_.factor(gamma_h);
    W_ = -gamma_h * J_;
    W_.diagonal().array() += 1.0;
    lu_.compute(W_);
    return 0;
  }

  int solve(Eigen::VectorXd& b) {
    if (rhs_.provides_linear_solve()) return rhs_.solve(b.data());
    work_ = lu_.solve(b);
    b = work_;
    return b.allFinite() ? 0 : 1;
  }

  StepOutcome& fail(StepOutcome& outcome, int status, MessageBuffer& message, double t) {
    outcome.failure = Failure::rhs_failed;
    if (message.empty())
      message.set("%s at t = %.17g s", status > 0 ? "the system failed repeatedly (recoverably)" : "the system failed",
                  t);
    return outcome;
  }

  RhsAdapter& rhs_;
  bool switching_;
  int phase_;
  int implicit_in_a_row_ = 0;
  double stage_rate_ = 0.0;  ///< the explicit stages' estimate of the stiff rate [1/s]
  Tableau tableau_;
  ExplicitTableau explicit_;
  std::array<Eigen::VectorXd, ExplicitTableau::kStages> k_;
  Eigen::VectorXd previous_stage_;
  double relative_tolerance_, absolute_tolerance_, max_step_;
  long max_steps_;
  int n_;
  int events_;  ///< switching functions of the system
  Eigen::VectorXd g0_, g1_;  ///< their values at the step's start and end
  std::array<Eigen::VectorXd, kStages> u_;
  Eigen::VectorXd f0_, stage_, x_new_, error_, work_;
  // Without the system's own solves: a dense W = df/dx and an LU of I - gamma h W.
  Eigen::MatrixXd J_, W_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  double jacobian_time_ = 0.0;
};

}  // namespace

std::unique_ptr<Stepper> make_rosenbrock_stepper(RhsAdapter& rhs, const Settings& settings, bool switching) {
  return std::make_unique<RosenbrockStepper>(rhs, settings, switching);
}

}  // namespace lwr::integrator
