#include "lwr/contact/collide.hpp"

#include <cmath>
#include <stdexcept>

#include "lwr/contact/distance.hpp"

namespace lwr::contact {

void collide_with_plane(const Pose& X_WP, const Shape& b, const Pose& X_WB, std::vector<ContactPoint>& out) {
  const Vec3 n_W = X_WP.R.col(2);  // outward normal of the half-space
  const double offset = n_W.dot(X_WP.p);
  // A feature point x_W of b's surface below the plane: a contact at the midpoint between it
  // and the plane's surface.
  const auto feature = [&](const Vec3& x_W) {
    const double depth = offset - n_W.dot(x_W);
    if (depth > 0.0) out.push_back({x_W + 0.5 * depth * n_W, n_W, depth});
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

void collide(const Shape& a, const Pose& X_WA, const Shape& b, const Pose& X_WB, std::vector<ContactPoint>& out) {
  if (a.type == Shape::Type::plane) return collide_with_plane(X_WA, b, X_WB, out);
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
  if (p.distance < 0.0) out.push_back({0.5 * (p.point_A_W + p.point_B_W), p.normal_W, -p.distance});
}

}  // namespace lwr::contact
