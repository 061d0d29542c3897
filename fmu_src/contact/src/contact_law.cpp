#include "lwr/contact/contact_law.hpp"

#include <algorithm>
#include <cmath>

namespace lwr::contact {

std::string ContactLaw::check() const {
  const auto finite = [](double x) { return std::isfinite(x); };
  if (!(finite(stiffness) && stiffness > 0.0)) return "contact stiffness must be finite and > 0";
  if (!(finite(exponent) && exponent >= 1.0)) return "contact exponent must be finite and >= 1";
  if (!(finite(damping) && damping >= 0.0)) return "contact damping must be finite and >= 0";
  if (!(finite(friction_coefficient) && friction_coefficient >= 0.0))
    return "friction coefficient must be finite and >= 0";
  if (!(finite(friction_velocity) && friction_velocity > 0.0)) return "friction velocity must be finite and > 0";
  return {};
}

double power_of_depth(double depth, double exponent) {
  if (exponent == 1.0) return depth;
  if (exponent == 1.5) return depth * std::sqrt(depth);
  if (exponent == 2.0) return depth * depth;
  return std::pow(depth, exponent);
}

ContactForce contact_force(const ContactLaw& law, double depth, const Vec3& normal, const Vec3& v_rel) {
  ContactForce out;
  if (!(depth > 0.0)) return out;
  const double spring = law.stiffness * power_of_depth(depth, law.exponent);  // k d^n [N]
  const double depth_rate = -normal.dot(v_rel);                         // dd/dt [m/s]
  out.normal_force = std::max(0.0, spring * (1.0 + law.damping * depth_rate));
  out.elastic_energy = spring * depth / (law.exponent + 1.0);

  const Vec3 v_t = v_rel + depth_rate * normal;  // v_rel minus its normal part
  const double speed = v_t.norm();
  Vec3 friction = Vec3::Zero();
  double saturation = 0.0;
  if (speed > 0.0) {
    saturation = std::tanh(speed / law.friction_velocity);
    friction = -(law.friction_coefficient * out.normal_force * saturation / speed) * v_t;
  }
  out.force_on_B = out.normal_force * normal + friction;
  out.spring = spring;
  out.depth_rate = depth_rate;
  out.sliding_speed = speed;
  out.friction_tanh = saturation;
  out.sliding_velocity = v_t;

  // Power out of the bodies: -f.v_rel = f_n dd/dt - f_t.v_t = dE/dt + dissipation, dE/dt = k d^n dd/dt.
  out.dissipated_power = (out.normal_force - spring) * depth_rate - friction.dot(v_t);
  return out;
}

}  // namespace lwr::contact
