// Ordinary differential equations with known behaviour, for the integrator tests and benchmark.
#ifndef LWR_TESTS_INTEGRATOR_TEST_SYSTEMS_H
#define LWR_TESTS_INTEGRATOR_TEST_SYSTEMS_H

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "lwr/integrator/ode_system.h"

namespace lwr::integrator::testing {

/// q'' = -omega^2 q + u, x = (q, qd), with a piecewise-constant input u [1/s^2] set by the test.
/// Exact over one interval of constant u: a rotation about the equilibrium q = u / omega^2.
class HarmonicOscillator : public OdeSystem {
 public:
  explicit HarmonicOscillator(double omega) : omega_(omega) {}
  int size() const override { return 2; }
  int derivatives(double, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xdot) override {
    xdot(0) = x(1);
    xdot(1) = -omega_ * omega_ * x(0) + u;
    return 0;
  }
  /// The exact state after dt [s] from x with the input held at u.
  Eigen::Vector2d exact(const Eigen::Vector2d& x, double dt) const {
    const double q_eq = u / (omega_ * omega_);
    const double c = std::cos(omega_ * dt), s = std::sin(omega_ * dt);
    return {q_eq + (x(0) - q_eq) * c + x(1) / omega_ * s, -(x(0) - q_eq) * omega_ * s + x(1) * c};
  }
  double u = 0.0;

 private:
  double omega_;
};

/// x' = -lambda x + u: exponential decay towards u / lambda; exact per interval of constant u.
class ExponentialDecay : public OdeSystem {
 public:
  explicit ExponentialDecay(double lambda) : lambda_(lambda) {}
  int size() const override { return 1; }
  int derivatives(double, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xdot) override {
    xdot(0) = -lambda_ * x(0) + u;
    return 0;
  }
  double exact(double x, double dt) const {
    const double x_eq = u / lambda_;
    return x_eq + (x - x_eq) * std::exp(-lambda_ * dt);
  }
  double u = 0.0;

 private:
  double lambda_;
};

/// x' = A x with A = R diag(-slow, -fast) R^T, R a rotation by 30 degrees: a stiff linear
/// system (fast / slow = stiffness ratio) whose two modes are coupled in the coordinates.
/// Provides its (constant) Jacobian when asked to.
class StiffLinear : public OdeSystem {
 public:
  StiffLinear(double slow, double fast, bool with_jacobian)
      : slow_(slow), fast_(fast), with_jacobian_(with_jacobian) {
    const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
    R_ << c, -s, s, c;
    A_ = R_ * Eigen::Vector2d(-slow, -fast).asDiagonal() * R_.transpose();
  }
  int size() const override { return 2; }
  int derivatives(double, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xdot) override {
    xdot = A_ * x;
    return 0;
  }
  bool provides_jacobian() const override { return with_jacobian_; }
  int jacobian(double, const Eigen::Ref<const Eigen::VectorXd>&,
               const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::MatrixXd> J) override {
    J = A_;
    return 0;
  }
  Eigen::Vector2d exact(const Eigen::Vector2d& x0, double t) const {
    const Eigen::Vector2d modes = R_.transpose() * x0;
    return R_ * Eigen::Vector2d(modes(0) * std::exp(-slow_ * t), modes(1) * std::exp(-fast_ * t));
  }

 private:
  double slow_, fast_;
  bool with_jacobian_;
  Eigen::Matrix2d R_, A_;
};

/// Seven pendulums [rad] coupled by torsion springs, with viscous damping and a
/// piecewise-constant torque input per pendulum: 14 nonlinear states (angles, then rates), the
/// size of the arm. With wall_stiffness > 0, each angle beyond +-limit [rad] meets a one-sided
/// spring-damper wall (stiffness [1/s^2], damping [1/s], per unit inertia), like a joint limit:
/// stiff while in contact.
class PendulumChain : public OdeSystem {
 public:
  static constexpr int kPendulums = 7;
  explicit PendulumChain(double wall_stiffness = 0.0, double wall_damping = 0.0,
                         double limit = 0.5)
      : wall_stiffness_(wall_stiffness), wall_damping_(wall_damping), limit_(limit) {
    u.fill(0.0);
  }
  int size() const override { return 2 * kPendulums; }
  int derivatives(double, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xdot) override {
    constexpr double gravity_over_length = 9.81 / 0.3;  // [1/s^2]
    constexpr double damping = 0.5;                     // [1/s]
    constexpr double coupling = 20.0;                   // [1/s^2]
    for (int i = 0; i < kPendulums; ++i) {
      const double q = x(i), qd = x(kPendulums + i);
      double qdd = -gravity_over_length * std::sin(q) - damping * qd + u[i];
      if (i > 0) qdd += coupling * (x(i - 1) - q);
      if (i + 1 < kPendulums) qdd += coupling * (x(i + 1) - q);
      if (wall_stiffness_ > 0.0) {
        // The damping fades in over the first milliradian, so that the wall torque stays
        // continuous at first contact (a jump there would make every method first order).
        constexpr double damping_ramp = 1e-3;  // [rad]
        const double penetration = q > limit_ ? q - limit_ : (q < -limit_ ? q + limit_ : 0.0);
        const double ramp = std::min(1.0, std::abs(penetration) / damping_ramp);
        qdd -= wall_stiffness_ * penetration + ramp * wall_damping_ * qd;
      }
      xdot(i) = qd;
      xdot(kPendulums + i) = qdd;
    }
    return 0;
  }
  std::array<double, kPendulums> u;  ///< input torques per unit inertia [rad/s^2]

 private:
  double wall_stiffness_, wall_damping_, limit_;
};

/// x' = -x, but from t_fail [s] on the right-hand side misbehaves as chosen.
class FailingSystem : public OdeSystem {
 public:
  enum class Mode { nan, recoverable_forever, unrecoverable, exception };
  FailingSystem(Mode mode, double t_fail) : mode_(mode), t_fail_(t_fail) {}
  int size() const override { return 2; }
  int derivatives(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xdot) override {
    if (t >= t_fail_) {
      switch (mode_) {
        case Mode::nan: xdot.setConstant(std::numeric_limits<double>::quiet_NaN()); return 0;
        case Mode::recoverable_forever: return 1;
        case Mode::unrecoverable: return -1;
        case Mode::exception: throw std::runtime_error("the model broke");
      }
    }
    xdot = -x;
    return 0;
  }

 private:
  Mode mode_;
  double t_fail_;
};

/// x' = -x, recording the latest time it was evaluated at [s].
class TimeRecorder : public OdeSystem {
 public:
  int size() const override { return 1; }
  int derivatives(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                  Eigen::Ref<Eigen::VectorXd> xdot) override {
    latest_time = std::max(latest_time, t);
    xdot = -x;
    return 0;
  }
  double latest_time = -std::numeric_limits<double>::infinity();
};

}  // namespace lwr::integrator::testing

#endif  // LWR_TESTS_INTEGRATOR_TEST_SYSTEMS_H
