#include "lwr/contact/collide.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "lwr/contact/bounds.hpp"
#include "lwr/contact/distance.hpp"

namespace lwr::contact {

void collide_with_plane(const Pose& X_WP, const Shape& b, const Pose& X_WB, std::vector<ContactPoint>& out,
                        double margin) {
  const Vec3 n_W = X_WP.R.col(2);  // outward normal of the half-space
  const double offset = n_W.dot(X_WP.p);
  // A feature point x_W of b's surface below the plane: a contact at the midpoint between it
  // and the plane's surface.
  const auto feature = [&](const Vec3& x_W) {
    const double depth = offset - n_W.dot(x_W);
    if (depth > -margin) out.push_back({x_W + 0.5 * depth * n_W, n_W, depth});
  };
  const Vec3 down_B = X_WB.R.transpose() * -n_W;  // the plane's inward normal, in B
  switch (b.type) {
    case Shape::Type::sphere: feature(X_WB.p - b.radius * n_W); break;
    case Shape::Type::capsule:
      for (double end : {-b.half_length, b.half_length})
        feature(X_WB.transform_point(Vec3(0.0, 0.0, end)) - b.radius * n_W);
      break;
    case Shape::Type::box:
      for (int corner = 0; corner < 8; ++corner) {
        const Vec3 c((corner & 1) ? b.half_extents.x() : -b.half_extents.x(),
                     (corner & 2) ? b.half_extents.y() : -b.half_extents.y(),
                     (corner & 4) ? b.half_extents.z() : -b.half_extents.z());
        feature(X_WB.transform_point(c));
      }
      break;
    case Shape::Type::cylinder: {
      // On each cap: the rim point deepest below the plane and the two 120 degrees from it.
      // Lying on its side only the deepest ones touch (one per cap); standing on a cap all
      // three do, a tripod.
      Vec3 radial(down_B.x(), down_B.y(), 0.0);
      const double length = radial.norm();
      radial = length > 1e-12 ? Vec3(radial / length) : Vec3::UnitX();
      for (double end : {-b.half_length, b.half_length})
        for (int k = 0; k < 3; ++k) {
          const double angle = k * 2.0 * M_PI / 3.0;
          const Vec3 e(std::cos(angle) * radial.x() - std::sin(angle) * radial.y(),
                       std::sin(angle) * radial.x() + std::cos(angle) * radial.y(), 0.0);
          feature(X_WB.transform_point(Vec3(b.radius * e.x(), b.radius * e.y(), end)));
        }
      break;
    }
    case Shape::Type::plane: throw std::invalid_argument("collide: a plane cannot touch a plane");
  }
}

bool box_face_contacts(const Shape& box, const Pose& X_WA, const Shape& b, const Pose& X_WB,
                       std::vector<ContactPoint>& out, double margin) {
  const Vec3& e = box.half_extents;
  const Vec3 d_W = X_WB.p - X_WA.p;
  // The face B is least deep through: the separating-axis test over the box's face normals.
  int axis = 0;
  double side = 1.0, best = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i)
    for (double s : {1.0, -1.0}) {
      const Vec3 n = s * X_WA.R.col(i);
      const double gap = n.dot(d_W) - e[i] - half_width(b, X_WB, n);
      if (gap > best) best = gap, axis = i, side = s;
    }
  // B must lie over the face's rectangle, clear of its edges, and not deeper in than half the
  // box along the face's normal: then the box is the face's half-space wherever B touches it.
  for (int j = 0; j < 3; ++j) {
    if (j == axis) continue;
    const Vec3 u = X_WA.R.col(j);
    if (std::abs(u.dot(d_W)) + half_width(b, X_WB, u) > e[j]) return false;
  }
  if (best < -0.5 * e[axis]) return false;
  if (best > margin) return true;  // apart: no points
  Pose X_WP;
  const Vec3 n = side * X_WA.R.col(axis);
  const Vec3 x = X_WA.R.col((axis + 1) % 3);
  X_WP.R.col(2) = n;
  X_WP.R.col(0) = x;
  X_WP.R.col(1) = n.cross(x);
  X_WP.p = X_WA.p + e[axis] * n;
  collide_with_plane(X_WP, b, X_WB, out, margin);
  return true;
}

void collide(const Shape& a, const Pose& X_WA, const Shape& b, const Pose& X_WB, std::vector<ContactPoint>& out,
             double margin) {
  if (a.type == Shape::Type::plane) return collide_with_plane(X_WA, b, X_WB, out, margin);
  if (b.type == Shape::Type::plane) throw std::invalid_argument("collide: the plane must be the first shape");
  // A sphere and a box in closed form (either way round: the normal flips, the midpoint stays);
  // every other pair by GJK/EPA.
  Proximity p;
  if (a.type == Shape::Type::sphere && b.type == Shape::Type::box) {
    p = sphere_box_distance(a, X_WA, b, X_WB);
  } else if (a.type == Shape::Type::box && b.type == Shape::Type::sphere) {
    p = sphere_box_distance(b, X_WB, a, X_WA);
    p.normal_W = -p.normal_W;
  } else {
    p = signed_distance(a, X_WA, b, X_WB);
  }
  if (p.distance < margin) out.push_back({0.5 * (p.point_A_W + p.point_B_W), p.normal_W, -p.distance});
}

}  // namespace lwr::contact
