// The contact scene reader on any text, then the contact world of what it accepts. The reader
// may only refuse with a SceneError that names the file; an accepted scene has its bodies in
// distinct slots 1..7 and usable shapes, and its contact world gives finite wrenches and energies
// for finite poses: every body at the origin (all overlapping each other), and every body
// resting in the arm's workspace, moving.
#include <cmath>
#include <set>
#include <string>

#include <Eigen/Geometry>

#include "fuzz_support.hpp"
#include "lwr/contact/scene.hpp"
#include "lwr/contact/world.hpp"

#ifndef LWR_FUZZ_SCENE_FOLDER
#error "LWR_FUZZ_SCENE_FOLDER: where relative robot descriptions are read (resources/scenes)"
#endif

namespace lwr::fuzz {
std::vector<Bytes> generated_seeds() { return {}; }  // the seeds are resources/scenes/*.xml
}  // namespace lwr::fuzz

namespace {

using namespace lwr::contact;
using lwr::fuzz::require;
constexpr int kSlots = 7;

void check_world(World& world, const std::vector<BodyMotion>& motions) {
  world.evaluate(motions, ContactLaw{});
  for (const BodyContacts& b : world.bodies()) {
    require(b.W_C.moment.allFinite() && b.W_C.force.allFinite(), "a contact wrench is not finite");
    require(std::isfinite(b.max_depth) && std::isfinite(b.normal_force) && b.normal_force >= 0.0,
            "a body's depth or normal force is not finite and >= 0");
  }
  require(std::isfinite(world.elastic_energy()) && std::isfinite(world.dissipated_power()) &&
              world.dissipated_power() >= 0.0,
          "the contact energy or dissipation is not finite and >= 0");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  Scene scene;
  try {
    scene = parse_scene(text, "fuzzed.xml", LWR_FUZZ_SCENE_FOLDER, kSlots);
  } catch (const SceneError& e) {
    require(std::string(e.what()).find("fuzzed.xml") != std::string::npos, "a refusal does not name the file");
    return 0;
  }
  std::set<int> slots;
  for (const SceneBody& b : scene.bodies) {
    require(b.index >= 1 && b.index <= kSlots, "a body outside the slots was accepted");
    require(slots.insert(b.index).second, "two bodies in one slot were accepted");
    for (const PlacedShape& s : b.shapes) require(s.shape.check().empty(), "an unusable body shape was accepted");
  }
  for (const Obstacle& o : scene.obstacles) {
    for (const PlacedShape& s : o.shapes) require(s.shape.check().empty(), "an unusable obstacle shape was accepted");
  }
  World world(scene);
  std::vector<BodyMotion> motions(kSlots);
  check_world(world, motions);  // all at the origin, at rest
  for (int k = 0; k < kSlots; ++k) {
    motions[k].X_WC.p = lwr::physics::Vec3(0.5, 0.1 * k - 0.3, 0.25 + 0.02 * k);
    motions[k].X_WC.R = Eigen::AngleAxisd(0.4 * k, lwr::physics::Vec3(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
    motions[k].w_C = lwr::physics::Vec3(1.0, -2.0, 0.5);
    motions[k].v_C = lwr::physics::Vec3(0.0, 0.3, -1.0);
  }
  check_world(world, motions);
  return 0;
}
