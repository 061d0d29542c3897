// A mass on a spring and a damper, in one dimension, as a bond-graph 1-junction: the
// inertia I (mass [kg]), the compliance C (of the spring [m/N]) and the resistance R (of the
// damper [N s/m]) share the velocity v and their efforts add up to the applied force F:
//
//   dx/dt = v
//   I dv/dt = F - R v - x / C        (no spring force when C = 0: a free block)
//
// The system is linear, so a step with F held constant (zero-order hold) has an exact
// solution: z(t + h) = Phi(h) z(t) + Gamma(h) F with z = (x, v), Phi = exp(A h) and
// Gamma = integral_0^h exp(A s) ds b.
//
// Contact slots (lwr/contact/contact_slot.hpp). Where a contact world hands over the contact
// points of the mass (a body translating along the world's x axis, its CoM at (x, 0, 0), not
// rotating), the contact law is integrated along the step instead of held, as the arm does:
// the force along x at a state z within the step is
//   F(z) = F_input + [F_slots(z) - F_slots(z0)],
// the held input corrected by how the slots' force changed since the step's start z0 (when
// the slots hold every contact, F_input = F_slots(z0) and this is the slots' force itself).
// The system is then nonlinear, and SlotDynamics is the ODE an Integrator advances over such
// a step; without an active slot the step is the exact one above. Nothing here knows of FMI.
#pragma once

#include <array>

#include <Eigen/Core>

#include "lwr/contact/contact_slot.hpp"
#include "lwr/integrator/ode_system.h"

namespace lwr::msd {

struct Parameters {
  double I = 1.0;  ///< mass [kg], > 0
  double C = 1.0;  ///< spring compliance [m/N], >= 0; 0: no spring
  double R = 1.0;  ///< damping [N s/m], >= 0
};

struct State {
  double x = 0.0;  ///< position of the mass [m], 0 where the spring is relaxed
  double v = 0.0;  ///< velocity [m/s]
};

/// The exact discretization of the system over one step, recomputed only when the
/// parameters or the step size change.
class ExactStep {
 public:
  /// Makes step() advance by h [s] with parameters p.
  void prepare(const Parameters& p, double h);
  /// The state h seconds after z with the force F [N] held constant.
  State step(const State& z, double F) const;

 private:
  Parameters parameters_{0.0, 0.0, 0.0};  // never valid: the first prepare() computes
  double h_ = 0.0;
  Eigen::Matrix2d phi_ = Eigen::Matrix2d::Identity();
  Eigen::Vector2d gamma_ = Eigen::Vector2d::Zero();
};

/// The mass with its contact slots over one step, state z = (x, v) [m, m/s].
class SlotDynamics final : public integrator::OdeSystem {
 public:
  /// Held inputs (written before each step).
  Parameters parameters;
  double F = 0.0;  ///< the input force along x [N]
  std::array<contact::ContactSlot, contact::kContactSlots> slots;
  contact::ContactLaw law;

  /// At the start of a step at (t, z), after the inputs above were written: the slots' points
  /// and force there, which the correction is taken from. Returns whether a slot is active
  /// (else the force is F all along and the exact step applies). Throws std::invalid_argument
  /// when an active slot's law is unusable.
  bool begin_step(double t, const State& z);
  /// The force on the mass along x at (t, z) within the step begun last [N].
  double applied_force(double t, const State& z) const;

  int size() const override { return 2; }
  int derivatives(double t, const Eigen::Ref<const Eigen::VectorXd>& z, Eigen::Ref<Eigen::VectorXd> zdot) override;
  /// df/dz with the contacts' stiffness and damping along x (their normal part, and the
  /// friction's damping on the tangential part of x).
  bool provides_jacobian() const override { return true; }
  int jacobian(double t, const Eigen::Ref<const Eigen::VectorXd>& z, const Eigen::Ref<const Eigen::VectorXd>& zdot,
               Eigen::Ref<Eigen::MatrixXd> J) override;
  /// The faster of the oscillation sqrt((1/C + k_contact) / I) and the decay (R + c_contact) / I [1/s].
  double stiff_rate(double t, const Eigen::Ref<const Eigen::VectorXd>& z) override;
  /// One per slot: its depth, so that a step ends where a contact begins or ends (the force's
  /// slope jumps there); constant 1 for an empty slot.
  int switching_function_count() const override { return contact::kContactSlots; }
  int switching_functions(double t, const Eigen::Ref<const Eigen::VectorXd>& z, Eigen::Ref<Eigen::VectorXd> g) override;

 private:
  /// The slots' force along x [N] and its slopes -dF/dx [N/m] and -dF/dv [N.s/m] at (t, x, v).
  struct SlotForce {
    double force = 0.0, stiffness = 0.0, damping = 0.0;
  };
  SlotForce slot_force(double t, double x, double v) const;
  double spring_stiffness() const { return parameters.C > 0.0 ? 1.0 / parameters.C : 0.0; }

  bool active_ = false;
  double t0_ = 0.0;      ///< start of the step [s]
  double x0_ = 0.0;      ///< position there [m]
  double offset_ = 0.0;  ///< F - F_slots(z0) [N]
};

}  // namespace lwr::msd
