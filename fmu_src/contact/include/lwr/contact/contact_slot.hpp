// Contact slots: the contact geometry the contact world hands to a body's own integration.
//
// Held over a communication step, a contact force feeds energy into every impact: the link
// moves into the table for a whole step while the force stays what it was at the step's start.
// So the ContactWorld also hands over, per body, the few contact points it found (and those
// within a speculative margin, which may begin to touch during the step), and the arm
// integrates the contact law along its own step: at time t into the step, with the body's pose
// and twist of that moment, the depth of a slot's point is
//
//   d(t) = d0 - n . (p(t) - p0) + n . v_other (t - t0),
//
// p(t) the slot's point moving with the body (given in its CoM frame C), p0 where it was at
// the communication point t0, n the contact normal (towards the body) and v_other the velocity
// of the other side's point (zero for an obstacle). The other shape is its tangent plane at
// the point, carried along with the other side's velocity: exact for the flat faces of a table
// or a floor, first order in the motion within a step otherwise. The force is the contact law
// of the ContactWorld (contact_law.hpp) at that depth and relative velocity, so at t0 it is
// the ContactWorld's force, bit for bit up to the rounding of the handed-over numbers.
//
// What the slots cannot hold (more points than slots, a contact that begins farther away than
// the speculative margin) stays in the plain wrench, held over the step.
#pragma once

#include <vector>

#include "lwr/contact/contact_law.hpp"
#include "lwr/contact/world.hpp"

namespace lwr::contact {

/// Contact slots per body of the FMU interfaces (the ContactWorld's outputs, the arm's inputs).
constexpr int kContactSlots = 4;

struct ContactSlot {
  /// Overlap at the communication point (> 0) or minus the gap (<= 0) [m].
  double depth = 0.0;
  /// The contact point (midway between the surfaces), fixed to the body, in its CoM frame C [m].
  Vec3 point_C = Vec3::Zero();
  /// Unit normal towards the body, the direction the contact pushes it, in the world W. Zero
  /// for an empty slot.
  Vec3 normal_W = Vec3::Zero();
  /// Velocity of the other side's material point at the contact, in W [m/s]; zero for an obstacle.
  Vec3 other_velocity_W = Vec3::Zero();

  /// A slot is in use when its normal is a unit vector (an empty one has zero).
  bool active() const { return normal_W.squaredNorm() > 0.25; }
};

/// The slots of body `body` (1-based) from the world's last evaluation, deepest first (touching
/// contacts, then speculative ones by their gap); unused slots are emptied. Returns how many of
/// the body's contacts found no slot (they stay in the plain wrench).
int fill_contact_slots(const World& world, const std::vector<BodyMotion>& motions, int body, ContactSlot* slots,
                       int slot_count);

/// Where a slot's point is and how the contact acts on the body there.
struct SlotContact {
  double depth = 0.0;         ///< d(t) [m]
  Vec3 point_W = Vec3::Zero();
  ContactForce force;         ///< on the body, at point_W
  /// d f_n / d depth [N/m] and d f_n / d (depth rate) [N.s/m] at this depth and rate, and the
  /// friction's damping (minus its derivative with respect to the sliding velocity) [N.s/m]
  /// along the sliding direction, mu f_n sech^2(s / v_s) / v_s, and across it in the tangent
  /// plane, mu f_n tanh(s / v_s) / s (both mu f_n / v_s at rest): the contact's stiffness for an
  /// implicit integrator.
  double normal_stiffness = 0.0;
  double normal_damping = 0.0;
  double friction_damping_along = 0.0;
  double friction_damping_across = 0.0;
  Vec3 sliding_direction_W = Vec3::Zero();  ///< unit, or zero at rest
};

/// The contact of slot s at time dt [s] after the communication point, on a body whose CoM frame
/// is at X_WC with angular velocity w_C and CoM velocity v_C (both in C), the slot's point
/// having been at p0_W at the communication point.
SlotContact slot_contact(const ContactLaw& law, const ContactSlot& s, const Vec3& p0_W, double dt, const Pose& X_WC,
                         const Vec3& w_C, const Vec3& v_C);

}  // namespace lwr::contact
