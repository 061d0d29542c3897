// URDF reader. It reads what a serial chain needs and checks each number as it reads it, so
// that a bad file fails here with its element named rather than later as a NaN.
//
// XML parsing is pugixml's, linked statically: this reader runs inside the FMUs, whose
// binaries may depend on nothing beyond libc, libm and libstdc++, and Debian ships tinyxml2
// only as a shared library (the master, a program, uses tinyxml2).
#include <pugixml.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "lwr/physics/description_file.hpp"
#include "lwr/physics/robot_description.hpp"

namespace lwr::physics {
namespace {

/// An XML element with the few queries the reader makes, and its line for messages.
class Element {
 public:
  Element() = default;
  Element(pugi::xml_node node, const std::vector<std::size_t>* line_starts) : node_(node), lines_(line_starts) {}

  explicit operator bool() const { return node_.type() == pugi::node_element; }
  const char* Name() const { return node_.name(); }
  /// The attribute's text, or null when it is absent.
  const char* Attribute(const char* name) const {
    const pugi::xml_attribute a = node_.attribute(name);
    return a ? a.value() : nullptr;
  }
  Element FirstChildElement(const char* name) const { return {node_.child(name), lines_}; }
  Element NextSiblingElement(const char* name) const { return {node_.next_sibling(name), lines_}; }
  /// 1-based line of the element's start in the source text.
  int GetLineNum() const {
    if (!lines_) return 0;
    const auto offset = static_cast<std::size_t>(node_.offset_debug());
    return static_cast<int>(std::upper_bound(lines_->begin(), lines_->end(), offset) - lines_->begin());
  }

 private:
  pugi::xml_node node_;
  const std::vector<std::size_t>* lines_ = nullptr;
};

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(Element where, const std::string& problem) const {
    std::ostringstream msg;
    msg << source_;
    if (where) msg << ":" << where.GetLineNum() << ": <" << where.Name() << describe(where) << ">";
    msg << ": " << problem;
    throw DescriptionError(msg.str());
  }

  static std::string describe(Element e) {
    const char* name = e.Attribute("name");
    return name ? std::string(" name=\"") + name + "\"" : std::string();
  }

  /// One finite number from an attribute.
  double number(Element e, const char* attr, std::optional<double> fallback) const {
    const char* text = e.Attribute(attr);
    if (!text) {
      if (fallback) return *fallback;
      fail(e, std::string("missing attribute '") + attr + "'");
    }
    const auto v = parse_numbers(e, attr, text);
    if (v.size() != 1) fail(e, std::string("attribute '") + attr + "' must be one number, got '" + text + "'");
    return v[0];
  }

  /// Three finite numbers from an attribute such as xyz="0 0 1".
  Vec3 vector3(Element e, const char* attr, const Vec3& fallback) const {
    const char* text = e.Attribute(attr);
    if (!text) return fallback;
    const auto v = parse_numbers(e, attr, text);
    if (v.size() != 3) fail(e, std::string("attribute '") + attr + "' must be three numbers, got '" + text + "'");
    return {v[0], v[1], v[2]};
  }

  std::vector<double> parse_numbers(Element e, const char* attr, const char* text) const {
    std::vector<double> out;
    const char* s = text;
    while (true) {
      while (*s == ' ' || *s == '\t' || *s == '\n' || *s == '\r') ++s;
      if (*s == '\0') break;
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(s, &end);
      if (end == s) fail(e, std::string("attribute '") + attr + "': unparsable number in '" + text + "'");
      if (!std::isfinite(v) || errno == ERANGE)
        fail(e, std::string("attribute '") + attr + "': non-finite number in '" + text + "'");
      out.push_back(v);
      s = end;
      if (*s != '\0' && *s != ' ' && *s != '\t' && *s != '\n' && *s != '\r')
        fail(e, std::string("attribute '") + attr + "': unparsable number in '" + text + "'");
    }
    return out;
  }

  Pose origin(Element parent) const {
    const Element o = parent.FirstChildElement("origin");
    if (!o) return Pose::Identity();
    Pose H;
    H.p = vector3(o, "xyz", Vec3::Zero());
    H.R = rotation_from_rpy(vector3(o, "rpy", Vec3::Zero()));
    return H;
  }

  InertialDescription inertial(Element e) const {
    InertialDescription in;
    in.origin = origin(e);
    const Element mass = e.FirstChildElement("mass");
    if (!mass) fail(e, "missing <mass>");
    in.mass = number(mass, "value", std::nullopt);
    if (!(in.mass > 0.0)) fail(mass, "mass must be positive, got " + std::to_string(in.mass));
    const Element I = e.FirstChildElement("inertia");
    if (!I) fail(e, "missing <inertia>");
    const double ixx = number(I, "ixx", std::nullopt), iyy = number(I, "iyy", std::nullopt),
                 izz = number(I, "izz", std::nullopt);
    const double ixy = number(I, "ixy", 0.0), ixz = number(I, "ixz", 0.0), iyz = number(I, "iyz", 0.0);
    in.inertia << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
    check_inertia(I, in.inertia);
    return in;
  }

  /// A physical inertia tensor is positive definite and its principal moments obey the
  /// triangle inequality (each at most the sum of the other two).
  void check_inertia(Element e, const Mat3& I) const {
    Eigen::SelfAdjointEigenSolver<Mat3> eig(I);
    const Vec3 d = eig.eigenvalues();
    if (!(d.minCoeff() > 0.0)) fail(e, "inertia is not positive definite");
    const double tol = 1e-12 * d.sum();
    if (d(0) + d(1) < d(2) - tol || d(0) + d(2) < d(1) - tol || d(1) + d(2) < d(0) - tol)
      fail(e, "inertia breaks the triangle inequality (principal moments " + std::to_string(d(0)) +
                  ", " + std::to_string(d(1)) + ", " + std::to_string(d(2)) + ")");
  }

  void collision(Element e, LinkDescription& link) const {
    const Element g = e.FirstChildElement("geometry");
    if (!g) fail(e, "missing <geometry>");
    CollisionShape s;
    s.origin = origin(e);
    if (const Element sph = g.FirstChildElement("sphere")) {
      s.type = CollisionShape::Type::Sphere;
      s.radius = positive(sph, "radius");
    } else if (const Element cyl = g.FirstChildElement("cylinder")) {
      s.type = CollisionShape::Type::Cylinder;
      s.radius = positive(cyl, "radius");
      s.length = positive(cyl, "length");
    } else if (const Element box = g.FirstChildElement("box")) {
      s.type = CollisionShape::Type::Box;
      s.size = vector3(box, "size", Vec3::Constant(-1.0));
      if (!(s.size.minCoeff() > 0.0)) fail(box, "box size must be three positive numbers");
    } else {
      // Meshes and other geometry are not used by the contact model; they are skipped.
      return;
    }
    link.collisions.push_back(s);
  }

  double positive(Element e, const char* attr) const {
    const double v = number(e, attr, std::nullopt);
    if (!(v > 0.0)) fail(e, std::string("attribute '") + attr + "' must be positive");
    return v;
  }

  JointDescription joint(Element e) const {
    JointDescription j;
    const char* name = e.Attribute("name");
    if (!name || !*name) fail(e, "joint without a name");
    j.name = name;
    const char* type = e.Attribute("type");
    if (!type) fail(e, "missing attribute 'type'");
    const std::string t = type;
    if (t == "revolute") j.type = JointDescription::Type::Revolute;
    else if (t == "continuous") j.type = JointDescription::Type::Continuous;
    else if (t == "prismatic") j.type = JointDescription::Type::Prismatic;
    else if (t == "fixed") j.type = JointDescription::Type::Fixed;
    else fail(e, "unknown joint type '" + t + "' (supported: revolute, continuous, prismatic, fixed)");
    const Element parent = e.FirstChildElement("parent");
    const Element child = e.FirstChildElement("child");
    if (!parent || !parent.Attribute("link")) fail(e, "missing <parent link=...>");
    if (!child || !child.Attribute("link")) fail(e, "missing <child link=...>");
    j.parent = parent.Attribute("link");
    j.child = child.Attribute("link");
    j.origin = origin(e);
    if (j.type != JointDescription::Type::Fixed) {
      if (const Element axis = e.FirstChildElement("axis")) {
        const Vec3 a = vector3(axis, "xyz", Vec3::UnitX());
        if (a.norm() < 1e-9) fail(axis, "joint axis is zero");
        j.axis = a.normalized();
      }
    }
    const Element limit = e.FirstChildElement("limit");
    if (j.type == JointDescription::Type::Revolute || j.type == JointDescription::Type::Prismatic) {
      if (!limit) fail(e, "a " + t + " joint needs <limit lower upper effort velocity>");
      j.has_limits = true;
      j.lower = number(limit, "lower", 0.0);
      j.upper = number(limit, "upper", 0.0);
      if (j.lower > j.upper) fail(limit, "lower limit above upper limit");
    }
    if (limit && j.type != JointDescription::Type::Fixed) {
      j.effort = number(limit, "effort", 0.0);
      j.velocity = number(limit, "velocity", 0.0);
    }
    if (const Element dyn = e.FirstChildElement("dynamics")) {
      j.damping = number(dyn, "damping", 0.0);
      j.friction = number(dyn, "friction", 0.0);
      if (j.damping < 0.0) fail(dyn, "negative damping");
      if (j.friction < 0.0) fail(dyn, "negative friction");
    }
    return j;
  }

  RobotDescription robot(Element root, const pugi::xml_document& doc) const {
    (void)doc;
    if (!root || std::string(root.Name()) != "robot") fail(Element(), "no <robot> element");
    RobotDescription d;
    d.source = source_;
    d.name = root.Attribute("name") ? root.Attribute("name") : "";
    std::set<std::string> link_names;
    for (Element e = root.FirstChildElement("link"); e; e = e.NextSiblingElement("link")) {
      LinkDescription link;
      const char* name = e.Attribute("name");
      if (!name || !*name) fail(e, "link without a name");
      link.name = name;
      if (!link_names.insert(link.name).second) fail(e, "duplicate link name");
      if (const Element in = e.FirstChildElement("inertial")) link.inertial = inertial(in);
      for (Element c = e.FirstChildElement("collision"); c; c = c.NextSiblingElement("collision"))
        collision(c, link);
      d.links.push_back(std::move(link));
    }
    std::set<std::string> joint_names;
    for (Element e = root.FirstChildElement("joint"); e; e = e.NextSiblingElement("joint")) {
      JointDescription j = joint(e);
      if (!joint_names.insert(j.name).second) fail(e, "duplicate joint name");
      if (!link_names.count(j.parent)) fail(e, "parent link '" + j.parent + "' is not defined");
      if (!link_names.count(j.child)) fail(e, "child link '" + j.child + "' is not defined");
      d.joints.push_back(std::move(j));
    }
    if (d.links.empty()) fail(root, "no links");
    return d;
  }

 private:
  std::string source_;
};

}  // namespace

const LinkDescription* RobotDescription::find_link(const std::string& link_name) const {
  for (const auto& l : links)
    if (l.name == link_name) return &l;
  return nullptr;
}

RobotDescription parse_urdf(const std::string& xml, const std::string& source) {
  std::vector<std::size_t> line_starts{0};
  for (std::size_t i = 0; i < xml.size(); ++i)
    if (xml[i] == '\n') line_starts.push_back(i + 1);
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(xml.data(), xml.size(), pugi::parse_default | pugi::parse_declaration);
  if (!parsed) {
    const auto offset = static_cast<std::size_t>(std::max<std::ptrdiff_t>(parsed.offset, 0));
    const auto line = std::upper_bound(line_starts.begin(), line_starts.end(), offset) - line_starts.begin();
    std::ostringstream msg;
    msg << source << ":" << line << ": malformed XML: " << parsed.description();
    throw DescriptionError(msg.str());
  }
  return Reader(source).robot(Element(doc.document_element(), &line_starts), doc);
}

RobotDescription read_urdf(const std::string& path) {
  std::string why;
  const std::optional<std::string> text = read_description_file(path, "the robot description file", why);
  if (!text) throw DescriptionError(why);
  return parse_urdf(*text, path);
}

}  // namespace lwr::physics
