// A contact scene as plain data: the moving bodies with their collision shapes, the static
// obstacles, and the pairs that never touch. Read from an XML file (format in
// resources/scenes/README.md):
//
//   <scene name="table">
//     <robot description="../kuka_lwr4plus.urdf" first_body="1"/>   <!-- bodies 1..7 -->
//     <body index="8" name="block"> <box size="0.1 0.1 0.1"/> </body>
//     <obstacle name="table"> <box size="0.8 1.2 0.04" xyz="0.7 0 0.28"/> </obstacle>
//     <obstacle name="floor"> <plane xyz="0 0 0" normal="0 0 1"/> </obstacle>
//     <ignore first="block" second="table"/>
//   </scene>
//
// Body k's shapes are posed in its centre-of-mass frame C, the frame whose pose and twist the
// contact world gets as inputs (for a robot link, the arm FMU's link[k] outputs); obstacle
// shapes are posed in the world frame W. A robot's moving links are bodies named after their
// URDF links; the shapes fixed to its root (its base) are the obstacle "<robot name>_base".
// Lengths in metres, angles in radians.
#pragma once

#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "lwr/contact/shape.hpp"

namespace lwr::contact {

/// A bad scene file. The message names the file, the line, the element and the problem.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SceneBody {
  int index = 0;                    ///< 1-based input/output slot of the contact world
  std::string name;
  std::vector<PlacedShape> shapes;  ///< X_FS = X_CS, in the body's CoM frame C
};

struct Obstacle {
  std::string name;
  std::vector<PlacedShape> shapes;  ///< X_FS = X_WS, in the world frame W
};

struct Scene {
  std::string name;
  std::string source;  ///< the file it came from, for messages
  int body_slots = 0;  ///< how many bodies the contact world has inputs for
  std::vector<SceneBody> bodies;  ///< by increasing index; slots not listed are empty
  std::vector<Obstacle> obstacles;
  /// Pairs that never touch: body index pairs (smaller first), and (body index, obstacle position).
  std::set<std::pair<int, int>> ignored_body_pairs;
  std::set<std::pair<int, std::size_t>> ignored_obstacle_pairs;

  const SceneBody* body(int index) const;
};

/// Reads a scene file for a contact world with `body_slots` bodies. A robot description is
/// read relative to the scene file's folder. Throws SceneError naming the file, the line and
/// the problem: unreadable file, malformed XML, unknown elements or attributes, bad numbers
/// or dimensions, body indices outside 1..body_slots or given twice, duplicate names, a robot
/// description that cannot be read or does not fit, ignore pairs naming unknown things.
Scene read_scene(const std::string& path, int body_slots);

/// The same from a scene document held in memory; `source` names it in messages and
/// `folder` is where relative robot descriptions are looked up.
Scene parse_scene(const std::string& xml, const std::string& source, const std::string& folder, int body_slots);

}  // namespace lwr::contact
