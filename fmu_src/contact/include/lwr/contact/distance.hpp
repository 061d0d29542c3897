// Signed distance between two convex shapes (GJK, and EPA for overlapping cores).
//
// The shapes' cores are compared first with GJK: while the cores are apart, the distance of
// the shapes is the core distance minus both margins, and the witness points and normal are
// exact (so sphere and capsule contacts are exact at any depth smaller than their radius).
// When the cores overlap (a box or cylinder touching anything, or a penetration deeper than
// a margin), GJK on the whole shapes finds a simplex around the origin of the Minkowski
// difference A - B and EPA expands it to the point of its boundary nearest the origin: the
// penetration depth and its direction.
#pragma once

#include "lwr/contact/shape.hpp"

namespace lwr::contact {

struct Proximity {
  /// Signed distance [m]: > 0 apart (the gap), < 0 overlapping (minus the depth of the
  /// smallest translation of B along normal_W that separates the shapes).
  double distance = 0.0;
  Vec3 normal_W = Vec3::UnitZ();  ///< unit, from A towards B, in the world frame W
  Vec3 point_A_W = Vec3::Zero();  ///< the point of A nearest B (deepest in B when overlapping) [m]
  Vec3 point_B_W = Vec3::Zero();  ///< the point of B nearest A (deepest in A when overlapping) [m]
  /// Whether the iterations met their tolerance (about 1e-10 m); if not, the result is the
  /// best estimate found, within a few micrometres for the shapes here.
  bool converged = true;
};

/// The signed distance between shapes a and b posed by X_WA and X_WB in the world frame W.
/// Neither may be a plane (see plane_contacts.hpp for those).
Proximity signed_distance(const Shape& a, const Pose& X_WA, const Shape& b, const Pose& X_WB);

/// The same for a sphere (A) and a box (B), in closed form: the box's point nearest the
/// sphere's centre (a clamp in the box's frame) or, with the centre inside the box, the
/// nearest face. What GJK/EPA find to their tolerance, at the cost of a few dozen operations.
Proximity sphere_box_distance(const Shape& sphere, const Pose& X_WA, const Shape& box, const Pose& X_WB);

}  // namespace lwr::contact
