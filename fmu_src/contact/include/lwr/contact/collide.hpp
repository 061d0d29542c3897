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
  double depth = 0.0;             ///< overlap along the normal, > 0 [m]
};

/// Appends to `out` the contact points of shape a (posed by X_WA) with shape b (X_WB); none
/// when they are apart. `a` may be a plane, `b` may not.
void collide(const Shape& a, const Pose& X_WA, const Shape& b, const Pose& X_WB, std::vector<ContactPoint>& out);

/// The contact points of shape b with the half-space of a plane whose frame is X_WP.
void collide_with_plane(const Pose& X_WP, const Shape& b, const Pose& X_WB, std::vector<ContactPoint>& out);

}  // namespace lwr::contact
