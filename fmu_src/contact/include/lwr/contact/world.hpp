// The contact world: the scene's bodies in their current poses and twists, every pair of
// shapes that may touch, and the contact wrench on each body. Stateless: the wrenches depend
// on the present poses and twists only (the contact law has no memory), so this is a function
// evaluated once per communication step.
//
// Each body's pose and twist are those of its centre-of-mass frame C (the arm FMU's link[k]
// outputs), and its wrench is returned about its CoM in C (the arm FMU's link[k] inputs).
// Obstacles do not move. Pairs skipped: obstacle-obstacle, and the scene's ignored pairs
// (adjacent robot links among them).
//
// The cost of an evaluation is what can touch: a pair runs its narrow phase (GJK/EPA, the
// sphere-box closed form, or the plane features) only when its bounds do not keep it apart:
// first a body's bounding sphere against an obstacle shape or another body's sphere (for all
// their pairs at once), then each pair's bounding spheres and the closed-form gaps of
// bounds.hpp, starting from the axis that separated the pair the last time (a pair that
// touched at the last call goes straight to the narrow phase). A body whose pose is bit for bit the last call's keeps its shapes' world poses, and a pair of
// two such bodies (or of such a body and an obstacle) keeps its contact points; only the forces,
// which depend on the twists and the law, are computed again. Neither shortcut changes a result:
// the pairs skipped are more than a micrometre apart, far beyond the narrow phase's error, and
// a narrow phase of the same poses gives the same points.
#pragma once

#include <vector>

#include "lwr/contact/collide.hpp"
#include "lwr/contact/contact_law.hpp"
#include "lwr/contact/scene.hpp"
#include "lwr/physics/screw.hpp"

namespace lwr::contact {

/// The motion of one body as the arm FMU outputs it.
struct BodyMotion {
  Pose X_WC;                 ///< pose of the CoM frame C in the world frame W
  Vec3 w_C = Vec3::Zero();   ///< angular velocity, in C [rad/s]
  Vec3 v_C = Vec3::Zero();   ///< velocity of the CoM, in C [m/s]
};

/// What the contacts do to one body.
struct BodyContacts {
  physics::Wrench W_C;        ///< moment about the CoM [N.m] and force [N], in C
  int contacts = 0;           ///< contact points on this body
  double max_depth = 0.0;     ///< deepest of them [m]
  double normal_force = 0.0;  ///< sum of their normal forces [N]
};

/// One contact point, for diagnostics and tests.
struct ContactRecord {
  int body_a = 0;          ///< body index of A, or 0 when A is an obstacle
  int obstacle_a = -1;     ///< obstacle position when A is an obstacle
  int body_b = 0;          ///< body index of B
  ContactPoint point;
  ContactForce force;
};

class World {
 public:
  explicit World(Scene scene);

  /// Evaluates every contact for the given motions, one per body slot (slot k at [k-1]).
  /// Slots without a body in the scene are not read.
  void evaluate(const std::vector<BodyMotion>& motions, const ContactLaw& law);

  const Scene& scene() const { return scene_; }
  /// Per body slot (slot k at [k-1]); zero for empty slots.
  const std::vector<BodyContacts>& bodies() const { return bodies_; }
  const std::vector<ContactRecord>& contacts() const { return contacts_; }
  double max_depth() const { return max_depth_; }
  double total_normal_force() const { return total_normal_force_; }
  /// Energy stored in the contacts' springs [J].
  double elastic_energy() const { return elastic_energy_; }
  /// Power the contacts dissipate (damping, friction) [W], >= 0.
  double dissipated_power() const { return dissipated_power_; }
  /// Number of shape pairs that are checked.
  std::size_t pair_count() const { return pairs_.size(); }
  /// Of these, in the last evaluation: the pairs whose narrow phase ran, and the pairs that kept
  /// their contact points from the call before because neither side moved.
  std::size_t narrow_phase_count() const { return narrow_phase_count_; }
  std::size_t unchanged_pair_count() const { return unchanged_pair_count_; }

  /// Pairs farther apart than this along an axis of their bounds are not passed to the narrow
  /// phase [m]: a thousand times the narrow phase's tolerance, far below any depth that matters.
  static constexpr double kBoundsMargin = 1e-6;

 private:
  /// A shape of an obstacle or a body, with what the broad phase needs of it.
  struct ShapeSlot {
    Shape shape;
    Pose X_FS;                    ///< in its obstacle's W or its body's C
    double bounding_radius = 0.0;  ///< Shape::bounding_radius()
  };
  /// Two shapes that may touch, and what the last evaluation found for them.
  struct Pair {
    std::size_t shape_a, shape_b;         ///< in shapes_
    Vec3 separating_axis = Vec3::Zero();  ///< the axis that kept them apart, or zero
    std::size_t first_point = 0;          ///< its contact points in points_
    std::size_t capacity = 0;             ///< the most points the pair can have
    std::size_t point_count = 0;
  };
  /// The pairs of one obstacle shape and a body, or of two bodies: consecutive in pairs_, and
  /// skipped together when the body's bounding sphere keeps them apart.
  struct Group {
    int body_a;                ///< 0 when A is an obstacle
    int obstacle_a;            ///< -1 when A is a body
    int body_b;
    std::size_t first_pair, end_pair;
    Vec3 separating_axis = Vec3::Zero();  ///< for an obstacle: the one from B's sphere, or zero
  };

  Scene scene_;
  std::vector<char> has_body_;          ///< per body slot
  std::vector<ShapeSlot> shapes_;       ///< the obstacles' shapes, then each body's
  std::vector<Pose> X_WS_;              ///< per shape, its world pose (fixed for obstacles)
  std::vector<std::size_t> first_shape_;  ///< per body slot, its first entry in shapes_ (and one past the last)
  std::vector<Vec3> sphere_centre_C_;   ///< per body slot, the centre of a sphere holding its shapes, in C
  std::vector<double> sphere_radius_;   ///< and its radius [m]
  std::vector<Vec3> sphere_centre_W_;   ///< that centre in the world, for the present poses
  std::vector<Pair> pairs_;
  std::vector<Group> groups_;
  std::vector<BodyContacts> bodies_;
  std::vector<ContactRecord> contacts_;
  std::vector<ContactPoint> scratch_;
  std::vector<Pose> last_X_WC_;           ///< per body slot, the pose of the last evaluation
  std::vector<char> moved_;               ///< per body slot: pose not bit for bit the last one
  bool evaluated_ = false;                ///< whether last_X_WC_ and the pairs' points are set
  std::vector<ContactPoint> points_;      ///< every pair's contact points, capacity each
  std::size_t narrow_phase_count_ = 0;
  std::size_t unchanged_pair_count_ = 0;
  double max_depth_ = 0.0;
  double total_normal_force_ = 0.0;
  double elastic_energy_ = 0.0;
  double dissipated_power_ = 0.0;
};

}  // namespace lwr::contact
