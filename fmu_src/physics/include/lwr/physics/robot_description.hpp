// The robot as described in its URDF, as plain data: what the file says, before it is
// assembled into a serial chain. Frames and units are the URDF's: metres, radians, kilograms,
// every origin relative to the parent frame.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "lwr/physics/screw.hpp"

namespace lwr::physics {

/// A bad robot description. The message names the file, the element and the problem.
class DescriptionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Collision primitive, posed by `origin` relative to its link's frame.
struct CollisionShape {
  enum class Type { Sphere, Cylinder, Box };
  Type type = Type::Sphere;
  Pose origin;            ///< H_link_shape; a cylinder's axis is the shape frame's z
  double radius = 0.0;    ///< sphere, cylinder [m]
  double length = 0.0;    ///< cylinder [m]
  Vec3 size = Vec3::Zero();  ///< box edge lengths [m]
};

/// <inertial>: mass [kg], inertia tensor [kg.m^2] about the CoM in the axes of the inertial
/// origin frame, whose pose in the link frame is `origin` (the link's CoM frame).
struct InertialDescription {
  Pose origin;
  double mass = 0.0;
  Mat3 inertia = Mat3::Zero();
};

struct LinkDescription {
  std::string name;
  std::optional<InertialDescription> inertial;  ///< absent: massless frame
  std::vector<CollisionShape> collisions;
};

struct JointDescription {
  enum class Type { Revolute, Continuous, Prismatic, Fixed };
  std::string name;
  Type type = Type::Fixed;
  std::string parent;
  std::string child;
  Pose origin;                   ///< H_parent_joint: the child link frame at q = 0
  Vec3 axis = Vec3::UnitX();     ///< unit axis in the joint frame (URDF default 1 0 0)
  bool has_limits = false;       ///< position limits (revolute, prismatic)
  double lower = 0.0;            ///< [rad] or [m]
  double upper = 0.0;
  double effort = 0.0;           ///< [N.m] or [N]; 0 when not given
  double velocity = 0.0;         ///< [rad/s] or [m/s]; 0 when not given
  double damping = 0.0;          ///< viscous [N.m.s/rad] or [N.s/m]
  double friction = 0.0;         ///< Coulomb [N.m] or [N]
};

struct RobotDescription {
  std::string name;
  std::string source;  ///< file it came from, for messages
  std::vector<LinkDescription> links;
  std::vector<JointDescription> joints;

  const LinkDescription* find_link(const std::string& name) const;
};

/// Reads a URDF file. Throws DescriptionError naming the file, the element and the problem:
/// missing or unreadable file, malformed XML, unknown joint type, zero axis, unparsable or
/// non-finite numbers, missing or non-positive mass, an inertia that is not positive definite
/// or breaks the triangle inequality, a joint naming an unknown link.
RobotDescription read_urdf(const std::string& path);

/// The same from a URDF document held in memory; `source` names it in messages.
RobotDescription parse_urdf(const std::string& xml, const std::string& source);

}  // namespace lwr::physics
