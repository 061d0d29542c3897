// Contact points between two shapes: where they overlap, how deep, and along which normal.
//
// A convex pair gives at most one point, at the deepest overlap (signed_distance(), or for a
// sphere and a box its closed form sphere_box_distance(), which agrees to rounding). Against a
// plane a shape gives one point per feature below the plane (a sphere's lowest point, each
// end of a capsule, each vertex of a box, three points on the rim of each cylinder cap), so
// that a box or a cylinder lying on a plane is carried at several points and rests there
// instead of rocking between its edges.
#pragma once

#include <vector>

#include "lwr/contact/shape.hpp"

namespace lwr::contact {

struct ContactPoint {
  Vec3 point_W = Vec3::Zero();    ///< midway between the two surfaces, in the world frame [m]
  Vec3 normal_W = Vec3::UnitZ();  ///< unit, from A towards B: the direction B is pushed in
  /// overlap along the normal [m]: > 0; or, for a point within the speculative margin of
  /// collide(), minus the gap (<= 0)
  double depth = 0.0;
};

/// Appends to `out` the contact points of shape a (posed by X_WA) with shape b (X_WB); none
/// when they are apart. `a` may be a plane, `b` may not. With a speculative `margin` [m] > 0,
/// the points of shapes less than that apart are given too, with depth minus their gap: where
/// a contact may begin within the next communication step (the arm integrates the contact law
/// along its step from these points; see the ContactWorld FMU's contact slots).
void collide(const Shape& a, const Pose& X_WA, const Shape& b, const Pose& X_WB, std::vector<ContactPoint>& out,
             double margin = 0.0);

/// The contact points of shape b (a capsule, cylinder or box) with the box `box`, when b lies
/// over one face of it, clear of its edges (its extent along the face's other two axes inside
/// the face) and less than half the box deep: the face's half-space is then the box wherever b
/// touches it, and the points are the plane's (a cylinder or box lying on the face touches at
/// each feature, where GJK/EPA gives one point somewhere on the line or face of contact).
/// Returns false, adding nothing, where that does not hold (GJK/EPA decides).
bool box_face_contacts(const Shape& box, const Pose& X_WA, const Shape& b, const Pose& X_WB,
                       std::vector<ContactPoint>& out, double margin = 0.0);

/// The contact points of shape b with the half-space of a plane whose frame is X_WP.
void collide_with_plane(const Pose& X_WP, const Shape& b, const Pose& X_WB, std::vector<ContactPoint>& out,
                        double margin = 0.0);

}  // namespace lwr::contact
