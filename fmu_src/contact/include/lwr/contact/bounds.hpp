// Tight bounds for the broad phase: is a pair of shapes apart along some axis?
//
// Every shape here is symmetric about its frame's origin, so its projection onto a unit axis n
// is an interval centred on n.p of half-width w(n), known in closed form (the support function
// minus n.p):
//
//   sphere     r
//   capsule    h |n.a| + r                           a the axis (z of S), h the half-length
//   cylinder   h |n.a| + r sqrt(1 - (n.a)^2)
//   box        e_x |n.R_x| + e_y |n.R_y| + e_z |n.R_z|   R_i the box's axes, e_i its half-extents
//
// The gap of the two intervals, |n.(p_B - p_A)| - w_A(n) - w_B(n), is a lower bound of the
// distance of the shapes (the distance along n cannot be smaller), whatever n is. It equals the
// distance when n is the direction between the nearest points, so the candidate axes are those
// that can be: the line between the centres (exact for two spheres), the faces of a box and the
// axes of capsules and cylinders, the cross products of box edges with those axes (with the
// face normals, what the separating-axis theorem needs for two boxes), and the direction from
// the point of a box nearest the other shape's centre (exact for a sphere at a box's edge or
// corner). Against a plane the gap along its normal is the exact distance.
//
// For a sphere against any shape, the direction from the other shape's nearest point to the
// sphere's centre (a clamp in that shape's coordinates) is the normal itself: one axis decides.
//
// A pair whose gap exceeds a margin along one of these axes cannot touch, and the narrow phase
// (GJK/EPA, distance.hpp; the plane features of collide.hpp) need not run: with a margin larger
// than the narrow phase's own error, skipping such pairs changes no result.
#pragma once

#include "lwr/contact/shape.hpp"

namespace lwr::contact {

/// Half-width of shape s (posed by X_WS) along the unit direction n_W [m]; infinite for a plane.
double half_width(const Shape& s, const Pose& X_WS, const Vec3& n_W);

/// The gap between the projections of a and b onto the unit axis n_W [m]: a lower bound of their
/// distance, negative when the projections overlap. Neither may be a plane.
double gap_along(const Shape& a, const Pose& X_WA, const Shape& b, const Pose& X_WB, const Vec3& n_W);

/// How far b lies above the plane whose frame is X_WP (along its normal, z of P) [m]: the exact
/// distance of b from the half-space, negative when b reaches into it.
double height_above_plane(const Pose& X_WP, const Shape& b, const Pose& X_WB);

/// Looks for an axis along which a and b are more than `margin` [m] apart. `hint` (any length;
/// zero for none) is tried first: the axis that separated the pair the last time. Returns the
/// unit axis, or the zero vector when no candidate separates them (they may touch). A plane
/// may be a (its normal is the only axis), not b.
Vec3 separating_axis(const Shape& a, const Pose& X_WA, const Shape& b, const Pose& X_WB, double margin, const Vec3& hint);

}  // namespace lwr::contact
