// Convex collision shapes, each in its own shape frame S, described by a support function.
//
// Every shape is a convex core swept by a sphere of radius margin(): a sphere is a point
// swept by its radius, a capsule a segment swept by its radius; a cylinder, a box and a plane
// have no margin (the core is the shape). The distance queries work on the cores and add the
// margins afterwards, which makes sphere and capsule contacts exact and smooth.
//
// Frames: a capsule's and a cylinder's axis is z of S, centred on S's origin; a box is centred
// on S's origin with its edges along S's axes; a plane is the boundary z = 0 of the solid
// half-space z <= 0 of S (its outward normal is +z). Lengths in metres.
#pragma once

#include <string>

#include "lwr/physics/screw.hpp"

namespace lwr::contact {

using physics::Mat3;
using physics::Pose;
using physics::Vec3;

struct Shape {
  enum class Type { sphere, capsule, cylinder, box, plane };

  Type type = Type::sphere;
  double radius = 0.0;                   ///< sphere, capsule, cylinder [m]
  double half_length = 0.0;              ///< capsule (of its segment), cylinder, along z of S [m]
  Vec3 half_extents = Vec3::Zero();      ///< box [m]

  static Shape sphere(double radius);
  /// A capsule of total length `length` + 2 `radius`: the segment of length `length` [m]
  /// along z, swept by `radius` [m].
  static Shape capsule(double radius, double length);
  static Shape cylinder(double radius, double length);
  /// A box of edge lengths `size` [m].
  static Shape box(const Vec3& size);
  /// The half-space z <= 0 of its frame.
  static Shape plane();

  /// Radius of the sphere swept around the core [m] (0 for cylinder, box, plane).
  double margin() const;
  /// A point of the core, in S, farthest along the direction d_S (any length, not zero).
  Vec3 core_support(const Vec3& d_S) const;
  /// Radius of a sphere about S's origin that holds the whole shape [m]; infinite for a plane.
  double bounding_radius() const;
  /// Why the dimensions are unusable (not finite, not > 0), or an empty string.
  std::string check() const;
};

std::string to_string(Shape::Type type);

/// A shape placed in some frame F: X_FS is the pose of the shape frame S in F.
struct PlacedShape {
  Shape shape;
  Pose X_FS;
};

}  // namespace lwr::contact
