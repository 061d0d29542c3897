#include "lwr/contact/contact_slot.hpp"

#include <algorithm>
#include <cmath>

namespace lwr::contact {
namespace {

Vec3 point_velocity(const std::vector<BodyMotion>& motions, int body, const Vec3& p_W) {
  if (body == 0) return Vec3::Zero();
  const BodyMotion& m = motions[body - 1];
  return m.X_WC.R * m.v_C + (m.X_WC.R * m.w_C).cross(p_W - m.X_WC.p);
}

}  // namespace

int fill_contact_slots(const World& world, const std::vector<BodyMotion>& motions, int body, ContactSlot* slots,
                       int slot_count) {
  for (int i = 0; i < slot_count; ++i) slots[i] = ContactSlot{};
  int used = 0, candidates = 0;
  const BodyMotion& m = motions[body - 1];
  const auto offer = [&](const ContactRecord& r) {
    if (r.body_b != body && r.body_a != body) return;
    ++candidates;
    const bool is_b = r.body_b == body;
    ContactSlot s;
    s.depth = r.point.depth;
    s.point_C = m.X_WC.R.transpose() * (r.point.point_W - m.X_WC.p);
    s.normal_W = is_b ? r.point.normal_W : Vec3(-r.point.normal_W);
    s.other_velocity_W = point_velocity(motions, is_b ? r.body_a : r.body_b, r.point.point_W);
    // Deepest first: insert in order, dropping the shallowest when the slots are full.
    int at = used;
    while (at > 0 && slots[at - 1].depth < s.depth) --at;
    if (at >= slot_count) return;
    for (int i = std::min(used, slot_count - 1); i > at; --i) slots[i] = slots[i - 1];
    slots[at] = s;
    used = std::min(used + 1, slot_count);
  };
  for (const ContactRecord& r : world.contacts()) offer(r);
  for (const ContactRecord& r : world.speculative()) offer(r);
  return candidates - used;
}

SlotContact slot_contact(const ContactLaw& law, const ContactSlot& s, const Vec3& p0_W, double dt, const Pose& X_WC,
                         const Vec3& w_C, const Vec3& v_C) {
  SlotContact c;
  const Vec3& n = s.normal_W;
  c.point_W = X_WC.transform_point(s.point_C);
  c.depth = s.depth - n.dot(c.point_W - p0_W) + n.dot(s.other_velocity_W) * dt;
  if (!(c.depth > 0.0)) return c;
  const Vec3 v_body = X_WC.R * v_C + (X_WC.R * w_C).cross(c.point_W - X_WC.p);
  const Vec3 v_rel = v_body - s.other_velocity_W;
  c.force = contact_force(law, c.depth, n, v_rel);
  const ContactForce& f = c.force;
  if (f.normal_force > 0.0) {
    c.normal_stiffness = law.exponent * f.spring / c.depth * (1.0 + law.damping * f.depth_rate);
    c.normal_damping = f.spring * law.damping;
    const double mu_fn = law.friction_coefficient * f.normal_force;
    const double ratio = f.sliding_speed / law.friction_velocity;
    c.friction_damping_along = mu_fn * (1.0 - f.friction_tanh * f.friction_tanh) / law.friction_velocity;
    // tanh(r) / r -> 1 as r -> 0, within a rounding below r = 1e-4
    c.friction_damping_across = ratio > 1e-4 ? mu_fn * f.friction_tanh / f.sliding_speed : mu_fn / law.friction_velocity;
    if (f.sliding_speed > 0.0) c.sliding_direction_W = f.sliding_velocity / f.sliding_speed;
  }
  return c;
}

}  // namespace lwr::contact
