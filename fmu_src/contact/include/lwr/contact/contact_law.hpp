// The compliant contact law: a Hunt-Crossley normal force and regularised Coulomb friction.
//
//   normal force      f_n = max(0, k d^n (1 + c dd/dt))         d the depth [m], n >= 1
//   friction force    f_t = -mu f_n tanh(|v_t| / v_s) v_t / |v_t|
//
// with v_t the sliding velocity of B relative to A at the contact point. The normal force is
// zero at first touch and grows with the depth, and its damping is proportional to the spring
// force, so there is no jump at impact and no pull when the surfaces part (Hunt and Crossley
// 1975). Its spring part has the potential E = k d^(n+1) / (n+1); the rest dissipates: the
// power that leaves the bodies is dE/dt plus a dissipation that is never negative.
#pragma once

#include <string>

#include "lwr/contact/shape.hpp"

namespace lwr::contact {

struct ContactLaw {
  double stiffness = 1e6;             ///< k [N/m^n]
  double exponent = 1.0;              ///< n [-], >= 1 (1: linear spring, 1.5: Hertz)
  double damping = 1.0;               ///< c [s/m], >= 0
  double friction_coefficient = 0.5;  ///< mu [-], >= 0
  double friction_velocity = 1e-3;    ///< v_s [m/s], > 0: sliding speed where friction is 76 % of mu f_n

  /// Why the values are unusable, or an empty string.
  std::string check() const;
};

struct ContactForce {
  Vec3 force_on_B = Vec3::Zero();  ///< on B at the contact point; A gets minus this [N]
  double normal_force = 0.0;       ///< f_n >= 0 [N]
  double elastic_energy = 0.0;     ///< E = k d^(n+1) / (n+1) [J]
  double dissipated_power = 0.0;   ///< >= 0 [W]
  // What the force was made of, for the derivatives an implicit integrator needs.
  double spring = 0.0;             ///< k d^n [N]
  double depth_rate = 0.0;         ///< dd/dt = -n . v_rel [m/s]
  double sliding_speed = 0.0;      ///< |v_t| [m/s]
  double friction_tanh = 0.0;      ///< tanh(|v_t| / friction_velocity)
  Vec3 sliding_velocity = Vec3::Zero();  ///< v_t [m/s]
};

/// d^n, exact and faster than std::pow for the exponents 1, 1.5 and 2 (the linear, the Hertz and
/// a quadratic law).
double power_of_depth(double depth, double exponent);

/// The force at one contact point: depth d > 0 [m] along the unit normal n (from A to B), and
/// v_rel [m/s], the velocity of B's material point there minus A's.
ContactForce contact_force(const ContactLaw& law, double depth, const Vec3& normal, const Vec3& v_rel);

}  // namespace lwr::contact
