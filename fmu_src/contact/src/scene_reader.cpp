// Scene file reader. Like the URDF reader it checks every number and name as it reads it, so
// that a bad file fails here with its line and element named, not later as a NaN force. An
// element or attribute it does not know is an error too: a misspelt attribute would otherwise
// silently leave a default in place. XML parsing is pugixml's, linked statically (this code
// runs inside an FMU).
#include <pugixml.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "lwr/contact/scene.hpp"
#include "lwr/physics/chain.hpp"
#include "lwr/physics/description_file.hpp"
#include "lwr/physics/robot_description.hpp"

namespace lwr::contact {
namespace {

class Reader {
 public:
  Reader(const std::string& xml, std::string source, std::string folder, int body_slots)
      : source_(std::move(source)), folder_(std::move(folder)), body_slots_(body_slots) {
    line_starts_.push_back(0);
    for (std::size_t i = 0; i < xml.size(); ++i)
      if (xml[i] == '\n') line_starts_.push_back(i + 1);
  }

  [[noreturn]] void fail(pugi::xml_node where, const std::string& problem) const {
    std::ostringstream msg;
    msg << source_;
    if (where.type() == pugi::node_element) {
      msg << ":" << line(where) << ": <" << where.name();
      if (const auto name = where.attribute("name")) msg << " name=\"" << name.value() << "\"";
      msg << ">";
    }
    msg << ": " << problem;
    throw SceneError(msg.str());
  }

  int line(pugi::xml_node node) const {
    const std::ptrdiff_t offset = node.offset_debug();
    if (offset < 0) return 0;
    return static_cast<int>(std::upper_bound(line_starts_.begin(), line_starts_.end(), static_cast<std::size_t>(offset)) -
                            line_starts_.begin());
  }

  /// Refuses any attribute of e not in `allowed`.
  void only_attributes(pugi::xml_node e, std::initializer_list<const char*> allowed) const {
    for (const pugi::xml_attribute a : e.attributes()) {
      bool known = false;
      for (const char* name : allowed) known |= std::strcmp(a.name(), name) == 0;
      if (!known) {
        std::string list;
        for (const char* name : allowed) list += (list.empty() ? "" : ", ") + std::string(name);
        fail(e, "unknown attribute '" + std::string(a.name()) + "' (allowed: " + (list.empty() ? "none" : list) + ")");
      }
    }
  }

  std::vector<double> numbers(pugi::xml_node e, const char* attr, const char* text) const {
    std::vector<double> out;
    const char* s = text;
    while (true) {
      while (*s == ' ' || *s == '\t' || *s == '\n' || *s == '\r') ++s;
      if (*s == '\0') break;
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(s, &end);
      if (end == s || (*end != '\0' && *end != ' ' && *end != '\t' && *end != '\n' && *end != '\r'))
        fail(e, std::string("attribute '") + attr + "': unparsable number in '" + text + "'");
      if (!std::isfinite(v) || errno == ERANGE)
        fail(e, std::string("attribute '") + attr + "': non-finite number in '" + text + "'");
      out.push_back(v);
      s = end;
    }
    return out;
  }

  double number(pugi::xml_node e, const char* attr) const {
    const pugi::xml_attribute a = e.attribute(attr);
    if (!a) fail(e, std::string("missing attribute '") + attr + "'");
    const auto v = numbers(e, attr, a.value());
    if (v.size() != 1) fail(e, std::string("attribute '") + attr + "' must be one number, got '" + a.value() + "'");
    return v[0];
  }

  Vec3 vector3(pugi::xml_node e, const char* attr, const Vec3& fallback, bool required = false) const {
    const pugi::xml_attribute a = e.attribute(attr);
    if (!a) {
      if (required) fail(e, std::string("missing attribute '") + attr + "'");
      return fallback;
    }
    const auto v = numbers(e, attr, a.value());
    if (v.size() != 3) fail(e, std::string("attribute '") + attr + "' must be three numbers, got '" + a.value() + "'");
    return {v[0], v[1], v[2]};
  }

  int integer(pugi::xml_node e, const char* attr) const {
    const double v = number(e, attr);
    if (v != std::floor(v) || std::abs(v) > 1e9) fail(e, std::string("attribute '") + attr + "' must be an integer");
    return static_cast<int>(v);
  }

  bool boolean(pugi::xml_node e, const char* attr, bool fallback) const {
    const pugi::xml_attribute a = e.attribute(attr);
    if (!a) return fallback;
    const std::string text = a.value();
    if (text == "true" || text == "1") return true;
    if (text == "false" || text == "0") return false;
    fail(e, std::string("attribute '") + attr + "' must be true or false, got '" + text + "'");
  }

  std::string name(pugi::xml_node e) const {
    const pugi::xml_attribute a = e.attribute("name");
    if (!a || std::string(a.value()).empty()) fail(e, "missing attribute 'name'");
    return a.value();
  }

  /// One shape element with its pose xyz, rpy (a plane: xyz and normal) in the parent frame.
  PlacedShape shape(pugi::xml_node e, bool plane_allowed) const {
    const std::string kind = e.name();
    PlacedShape placed;
    if (kind == "plane") {
      if (!plane_allowed) fail(e, "a plane is unbounded: it can be an obstacle, not part of a moving body");
      only_attributes(e, {"xyz", "normal"});
      const Vec3 normal = vector3(e, "normal", Vec3::UnitZ());
      if (!(normal.norm() > 1e-9)) fail(e, "attribute 'normal' must not be zero");
      placed.shape = Shape::plane();
      placed.X_FS.p = vector3(e, "xyz", Vec3::Zero());
      placed.X_FS.R = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), normal.normalized()).toRotationMatrix();
      return placed;
    }
    if (kind == "sphere") {
      only_attributes(e, {"radius", "xyz", "rpy"});
      placed.shape = Shape::sphere(number(e, "radius"));
    } else if (kind == "capsule") {
      only_attributes(e, {"radius", "length", "xyz", "rpy"});
      placed.shape = Shape::capsule(number(e, "radius"), number(e, "length"));
    } else if (kind == "cylinder") {
      only_attributes(e, {"radius", "length", "xyz", "rpy"});
      placed.shape = Shape::cylinder(number(e, "radius"), number(e, "length"));
    } else if (kind == "box") {
      only_attributes(e, {"size", "xyz", "rpy"});
      placed.shape = Shape::box(vector3(e, "size", Vec3::Zero(), true));
    } else {
      fail(e, "unknown shape (known: sphere, capsule, cylinder, box" + std::string(plane_allowed ? ", plane)" : ")"));
    }
    if (const std::string why = placed.shape.check(); !why.empty()) fail(e, why);
    placed.X_FS.p = vector3(e, "xyz", Vec3::Zero());
    placed.X_FS.R = physics::rotation_from_rpy(vector3(e, "rpy", Vec3::Zero()));
    return placed;
  }

  std::vector<PlacedShape> shapes(pugi::xml_node group, bool planes_allowed) const {
    std::vector<PlacedShape> out;
    for (pugi::xml_node child = group.first_child(); child; child = child.next_sibling()) {
      if (child.type() != pugi::node_element) continue;
      out.push_back(shape(child, planes_allowed));
    }
    if (out.empty()) fail(group, "has no shapes");
    return out;
  }

  void add_body(pugi::xml_node where, SceneBody body) {
    if (body.index < 1 || body.index > body_slots_)
      fail(where, "body " + std::to_string(body.index) + " is outside 1.." + std::to_string(body_slots_) +
                      " (this contact world has " + std::to_string(body_slots_) + " body slots)");
    for (const SceneBody& other : scene_.bodies)
      if (other.index == body.index)
        fail(where, "body " + std::to_string(body.index) + " is already '" + other.name + "'");
    claim_name(where, body.name);
    body_names_[body.name] = body.index;
    scene_.bodies.push_back(std::move(body));
  }

  void claim_name(pugi::xml_node where, const std::string& name) {
    if (body_names_.count(name) || obstacle_names_.count(name))
      fail(where, "the name '" + name + "' is used twice (bodies and obstacles need distinct names)");
  }

  void robot(pugi::xml_node e) {
    only_attributes(e, {"description", "first_body", "self_collision"});
    const pugi::xml_attribute file = e.attribute("description");
    if (!file || std::string(file.value()).empty()) fail(e, "missing attribute 'description' (the robot's URDF)");
    std::string path = file.value();
    if (path[0] != '/' && !folder_.empty()) path = folder_ + "/" + path;
    const int first = e.attribute("first_body") ? integer(e, "first_body") : 1;
    const bool self_collision = boolean(e, "self_collision", true);

    physics::SerialChain chain;
    try {
      chain = physics::SerialChain::from_description(physics::read_urdf(path));
    } catch (const physics::DescriptionError& error) {
      fail(e, std::string("robot description: ") + error.what());
    }
    const int last = first + chain.dof() - 1;
    if (first < 1 || last > body_slots_)
      fail(e, "the robot's " + std::to_string(chain.dof()) + " moving links would be bodies " + std::to_string(first) + ".." +
                  std::to_string(last) + ", outside 1.." + std::to_string(body_slots_));

    const auto convert = [&](const physics::CollisionShape& s) {
      switch (s.type) {
        case physics::CollisionShape::Type::Sphere: return Shape::sphere(s.radius);
        case physics::CollisionShape::Type::Cylinder: return Shape::cylinder(s.radius, s.length);
        case physics::CollisionShape::Type::Box: break;
      }
      return Shape::box(s.size);
    };
    const auto checked = [&](const physics::CollisionShape& s, const std::string& link) {
      Shape shape = convert(s);
      if (const std::string why = shape.check(); !why.empty())
        fail(e, path + ": link '" + link + "': a collision " + to_string(shape.type) + ": " + why);
      return shape;
    };

    if (!chain.base_collisions.empty()) {
      Obstacle base;
      base.name = chain.name + "_base";  // the root link is often just "world"
      for (const auto& s : chain.base_collisions) base.shapes.push_back({checked(s, base.name), chain.X_world_base * s.origin});
      claim_name(e, base.name);
      obstacle_names_[base.name] = scene_.obstacles.size();
      scene_.ignored_obstacle_pairs.insert({first, scene_.obstacles.size()});  // the base carries link 1
      scene_.obstacles.push_back(std::move(base));
    }
    for (int i = 0; i < chain.dof(); ++i) {
      const physics::Link& link = chain.links[i];
      SceneBody body;
      body.index = first + i;
      body.name = link.name;
      // H_CS = H_BC^-1 H_BL H_LS: from the URDF link frame L to the CoM frame C.
      const Pose X_com_link = link.X_body_com.inverse() * link.X_body_link;
      for (const auto& s : link.collisions) body.shapes.push_back({checked(s, link.name), X_com_link * s.origin});
      add_body(e, std::move(body));
      // Neighbours share a joint: their shapes overlap there by design.
      if (i > 0) scene_.ignored_body_pairs.insert({first + i - 1, first + i});
      if (!self_collision)
        for (int j = 0; j < i; ++j) scene_.ignored_body_pairs.insert({first + j, first + i});
    }
  }

  void ignore(pugi::xml_node e) {
    only_attributes(e, {"first", "second"});
    const auto lookup = [&](const char* attr) -> std::pair<bool, int> {
      const pugi::xml_attribute a = e.attribute(attr);
      if (!a) fail(e, std::string("missing attribute '") + attr + "'");
      const std::string name = a.value();
      if (auto b = body_names_.find(name); b != body_names_.end()) return {true, b->second};
      if (auto o = obstacle_names_.find(name); o != obstacle_names_.end()) return {false, static_cast<int>(o->second)};
      fail(e, std::string("attribute '") + attr + "': no body or obstacle is called '" + name +
                  "' (an <ignore> comes after what it names)");
    };
    const auto first = lookup("first");
    const auto second = lookup("second");
    if (!first.first && !second.first) fail(e, "two obstacles never touch anyway: an <ignore> needs a body");
    if (first.first && second.first) {
      if (first.second == second.second) fail(e, "a body does not touch itself: first and second are the same");
      scene_.ignored_body_pairs.insert({std::min(first.second, second.second), std::max(first.second, second.second)});
    } else {
      const int body = first.first ? first.second : second.second;
      const int obstacle = first.first ? second.second : first.second;
      scene_.ignored_obstacle_pairs.insert({body, static_cast<std::size_t>(obstacle)});
    }
  }

  Scene read(const std::string& xml) {
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed = doc.load_buffer(xml.data(), xml.size());
    if (!parsed) {
      const auto offset = static_cast<std::size_t>(std::max<std::ptrdiff_t>(parsed.offset, 0));
      const int at = static_cast<int>(std::upper_bound(line_starts_.begin(), line_starts_.end(), offset) - line_starts_.begin());
      throw SceneError(source_ + ":" + std::to_string(at) + ": malformed XML: " + parsed.description());
    }
    const pugi::xml_node root = doc.document_element();
    if (std::string(root.name()) != "scene")
      fail(root, "the root element must be <scene>, not <" + std::string(root.name()) + ">");
    only_attributes(root, {"name"});
    scene_.name = root.attribute("name").value();
    scene_.source = source_;
    scene_.body_slots = body_slots_;
    for (pugi::xml_node e = root.first_child(); e; e = e.next_sibling()) {
      if (e.type() != pugi::node_element) continue;
      const std::string kind = e.name();
      if (kind == "robot") {
        robot(e);
      } else if (kind == "body") {
        only_attributes(e, {"index", "name"});
        SceneBody body;
        body.index = integer(e, "index");
        body.name = name(e);
        body.shapes = shapes(e, false);
        add_body(e, std::move(body));
      } else if (kind == "obstacle") {
        only_attributes(e, {"name"});
        Obstacle obstacle;
        obstacle.name = name(e);
        obstacle.shapes = shapes(e, true);
        claim_name(e, obstacle.name);
        obstacle_names_[obstacle.name] = scene_.obstacles.size();
        scene_.obstacles.push_back(std::move(obstacle));
      } else if (kind == "ignore") {
        ignore(e);
      } else {
        fail(e, "unknown element (known: robot, body, obstacle, ignore)");
      }
    }
    if (scene_.bodies.empty()) fail(root, "no bodies: nothing can touch anything");
    std::sort(scene_.bodies.begin(), scene_.bodies.end(), [](const SceneBody& a, const SceneBody& b) { return a.index < b.index; });
    return std::move(scene_);
  }

 private:
  std::string source_;
  std::string folder_;
  int body_slots_;
  std::vector<std::size_t> line_starts_;
  Scene scene_;
  std::map<std::string, int> body_names_;
  std::map<std::string, std::size_t> obstacle_names_;
};

}  // namespace

const SceneBody* Scene::body(int index) const {
  for (const SceneBody& b : bodies)
    if (b.index == index) return &b;
  return nullptr;
}

Scene parse_scene(const std::string& xml, const std::string& source, const std::string& folder, int body_slots) {
  return Reader(xml, source, folder, body_slots).read(xml);
}

Scene read_scene(const std::string& path, int body_slots) {
  std::string why;
  const std::optional<std::string> text = lwr::physics::read_description_file(path, "the scene file", why);
  if (!text) throw SceneError(why);
  const std::size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? std::string(".") : path.substr(0, slash == 0 ? 1 : slash);
  return parse_scene(*text, path, folder, body_slots);
}

}  // namespace lwr::contact
