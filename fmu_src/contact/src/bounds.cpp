#include "lwr/contact/bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace lwr::contact {
namespace {

bool has_axis(const Shape& s) { return s.type == Shape::Type::capsule || s.type == Shape::Type::cylinder; }

/// The point of the core of s (posed by X_WS) nearest p_W, and whether p_W is outside the core:
/// a clamp in the core's own coordinates (a box is a product of three intervals, a cylinder of
/// a disc and an interval, a capsule's core is a segment, a sphere's its centre).
bool nearest_point_of_core(const Shape& s, const Pose& X_WS, const Vec3& p_W, Vec3& nearest_W) {
  const Vec3 p_S = X_WS.R.transpose() * (p_W - X_WS.p);
  Vec3 q = p_S;
  switch (s.type) {
    case Shape::Type::sphere: q.setZero(); break;
    case Shape::Type::capsule: q = Vec3(0.0, 0.0, std::clamp(p_S.z(), -s.half_length, s.half_length)); break;
    case Shape::Type::cylinder: {
      q.z() = std::clamp(p_S.z(), -s.half_length, s.half_length);
      const double radial = std::hypot(p_S.x(), p_S.y());
      if (radial > s.radius) {
        q.x() = p_S.x() * (s.radius / radial);
        q.y() = p_S.y() * (s.radius / radial);
      }
      break;
    }
    case Shape::Type::box: q = p_S.cwiseMax(-s.half_extents).cwiseMin(s.half_extents); break;
    case Shape::Type::plane: return false;
  }
  nearest_W = X_WS.transform_point(q);
  return q != p_S;
}

}  // namespace

double half_width(const Shape& s, const Pose& X_WS, const Vec3& n) {
  switch (s.type) {
    case Shape::Type::sphere: return s.radius;
    case Shape::Type::capsule: return s.half_length * std::abs(n.dot(X_WS.R.col(2))) + s.radius;
    case Shape::Type::cylinder: {
      const double along = n.dot(X_WS.R.col(2));
      return s.half_length * std::abs(along) + s.radius * std::sqrt(std::max(0.0, 1.0 - along * along));
    }
    case Shape::Type::box:
      return s.half_extents.x() * std::abs(n.dot(X_WS.R.col(0))) + s.half_extents.y() * std::abs(n.dot(X_WS.R.col(1))) +
             s.half_extents.z() * std::abs(n.dot(X_WS.R.col(2)));
    case Shape::Type::plane: break;
  }
  return std::numeric_limits<double>::infinity();
}

double gap_along(const Shape& a, const Pose& X_WA, const Shape& b, const Pose& X_WB, const Vec3& n) {
  return std::abs(n.dot(X_WB.p - X_WA.p)) - half_width(a, X_WA, n) - half_width(b, X_WB, n);
}

double height_above_plane(const Pose& X_WP, const Shape& b, const Pose& X_WB) {
  const Vec3 n = X_WP.R.col(2);
  return n.dot(X_WB.p - X_WP.p) - half_width(b, X_WB, n);
}

Vec3 separating_axis(const Shape& a, const Pose& X_WA, const Shape& b, const Pose& X_WB, double margin, const Vec3& hint) {
  if (b.type == Shape::Type::plane) throw std::invalid_argument("separating_axis: the plane must be the first shape");
  if (a.type == Shape::Type::plane)
    return height_above_plane(X_WA, b, X_WB) > margin ? Vec3(X_WA.R.col(2)) : Vec3::Zero();

  // Each candidate is normalised here; near-zero ones (parallel axes in a cross product, a
  // centre on the other's) say nothing and are skipped.
  const auto separates = [&](const Vec3& axis) {
    const double length2 = axis.squaredNorm();
    if (!(length2 > 1e-20)) return false;
    return gap_along(a, X_WA, b, X_WB, axis / std::sqrt(length2)) > margin;
  };
  const auto unit = [](const Vec3& axis) { return Vec3(axis.normalized()); };
  if (separates(hint)) return unit(hint);
  // A sphere against anything: the direction from the other's nearest point to the sphere's
  // centre is the normal, and the gap along it the distance. No other axis can do better.
  if (a.type == Shape::Type::sphere || b.type == Shape::Type::sphere) {
    const bool a_sphere = a.type == Shape::Type::sphere;
    const Shape& other = a_sphere ? b : a;
    const Pose& X_WO = a_sphere ? X_WB : X_WA;
    const Vec3& centre = a_sphere ? X_WA.p : X_WB.p;
    Vec3 nearest;
    if (!nearest_point_of_core(other, X_WO, centre, nearest)) return Vec3::Zero();  // centre inside
    const Vec3 axis = centre - nearest;
    return separates(axis) ? unit(axis) : Vec3::Zero();
  }
  const Vec3 centres = X_WB.p - X_WA.p;
  if (separates(centres)) return unit(centres);
  for (const auto* side : {&X_WA, &X_WB}) {
    const Shape& s = side == &X_WA ? a : b;
    if (s.type == Shape::Type::box)
      for (int i = 0; i < 3; ++i)
        if (separates(side->R.col(i))) return side->R.col(i);
    if (has_axis(s) && separates(side->R.col(2))) return side->R.col(2);
  }
  // Edge against edge: box edges, and capsule and cylinder axes (a cylinder's rim is no edge
  // direction, but its axis crossed with a box edge is the normal of their nearest features
  // when it lies flat against the edge).
  const auto edges = [](const Shape& s, const Pose& X, Vec3* out) {
    if (s.type == Shape::Type::box) {
      for (int i = 0; i < 3; ++i) out[i] = X.R.col(i);
      return 3;
    }
    if (has_axis(s)) {
      out[0] = X.R.col(2);
      return 1;
    }
    return 0;
  };
  Vec3 edges_a[3], edges_b[3];
  const int na = edges(a, X_WA, edges_a), nb = edges(b, X_WB, edges_b);
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nb; ++j) {
      const Vec3 axis = edges_a[i].cross(edges_b[j]);
      if (separates(axis)) return unit(axis);
    }
  // A box against a shape whose centre is outside it: from the box's nearest point to that
  // centre (near the box's edges and corners).
  Vec3 nearest;
  if (a.type == Shape::Type::box && nearest_point_of_core(a, X_WA, X_WB.p, nearest) && separates(X_WB.p - nearest))
    return unit(X_WB.p - nearest);
  if (b.type == Shape::Type::box && nearest_point_of_core(b, X_WB, X_WA.p, nearest) && separates(nearest - X_WA.p))
    return unit(nearest - X_WA.p);
  return Vec3::Zero();
}

}  // namespace lwr::contact
