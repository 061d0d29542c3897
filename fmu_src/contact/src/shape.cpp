#include "lwr/contact/shape.hpp"

#include <cmath>
#include <limits>

namespace lwr::contact {

Shape Shape::sphere(double radius) {
  Shape s;
  s.type = Type::sphere;
  s.radius = radius;
  return s;
}

Shape Shape::capsule(double radius, double length) {
  Shape s;
  s.type = Type::capsule;
  s.radius = radius;
  s.half_length = 0.5 * length;
  return s;
}

Shape Shape::cylinder(double radius, double length) {
  Shape s;
  s.type = Type::cylinder;
  s.radius = radius;
  s.half_length = 0.5 * length;
  return s;
}

Shape Shape::box(const Vec3& size) {
  Shape s;
  s.type = Type::box;
  s.half_extents = 0.5 * size;
  return s;
}

Shape Shape::plane() {
  Shape s;
  s.type = Type::plane;
  return s;
}

double Shape::margin() const {
  return type == Type::sphere || type == Type::capsule ? radius : 0.0;
}

Vec3 Shape::core_support(const Vec3& d) const {
  // Ties (a zero component) go to the positive side: any point of the supporting face will do.
  const auto sign = [](double x) { return x < 0.0 ? -1.0 : 1.0; };
  switch (type) {
    case Type::sphere: return Vec3::Zero();
    case Type::capsule: return {0.0, 0.0, sign(d.z()) * half_length};
    case Type::cylinder: {
      const double radial = std::hypot(d.x(), d.y());
      const double z = sign(d.z()) * half_length;
      // Along the axis the whole cap supports; its centre is one of its points.
      if (radial <= 1e-300) return {0.0, 0.0, z};
      return {radius * d.x() / radial, radius * d.y() / radial, z};
    }
    case Type::box:
      return {sign(d.x()) * half_extents.x(), sign(d.y()) * half_extents.y(),
              sign(d.z()) * half_extents.z()};
    case Type::plane: break;  // unbounded: handled by the plane contacts, never by support
  }
  return Vec3::Zero();
}

double Shape::bounding_radius() const {
  switch (type) {
    case Type::sphere: return radius;
    case Type::capsule: return half_length + radius;
    case Type::cylinder: return std::hypot(radius, half_length);
    case Type::box: return half_extents.norm();
    case Type::plane: break;
  }
  return std::numeric_limits<double>::infinity();
}

std::string Shape::check() const {
  const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  switch (type) {
    case Type::sphere:
      if (!positive(radius)) return "radius must be finite and > 0";
      break;
    case Type::capsule:
      if (!positive(radius)) return "radius must be finite and > 0";
      if (!(std::isfinite(half_length) && half_length >= 0.0)) return "length must be finite and >= 0";
      break;
    case Type::cylinder:
      if (!positive(radius)) return "radius must be finite and > 0";
      if (!positive(half_length)) return "length must be finite and > 0";
      break;
    case Type::box:
      if (!(positive(half_extents.x()) && positive(half_extents.y()) && positive(half_extents.z())))
        return "every edge length must be finite and > 0";
      break;
    case Type::plane: break;
  }
  return {};
}

std::string to_string(Shape::Type type) {
  switch (type) {
    case Shape::Type::sphere: return "sphere";
    case Shape::Type::capsule: return "capsule";
    case Shape::Type::cylinder: return "cylinder";
    case Shape::Type::box: return "box";
    case Shape::Type::plane: return "plane";
  }
  return "?";
}

}  // namespace lwr::contact
