#include "lwr/contact/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "lwr/contact/bounds.hpp"

namespace lwr::contact {
namespace {

/// The most contact points collide() gives for a pair (see collide.hpp): a point per feature
/// against a plane, one point for two convex shapes.
std::size_t most_points(const Shape& a, const Shape& b) {
  // An obstacle's box face acts as a plane (box_face_contacts); bodies' boxes give one point.
  if (a.type != Shape::Type::plane && !(a.type == Shape::Type::box && b.type != Shape::Type::sphere)) return 1;
  switch (b.type) {
    case Shape::Type::sphere: return 1;
    case Shape::Type::capsule: return 2;
    case Shape::Type::cylinder: return 6;
    case Shape::Type::box: return 8;
    case Shape::Type::plane: break;
  }
  throw std::invalid_argument("World: a plane cannot touch a plane");
}

}  // namespace

World::World(Scene scene) : scene_(std::move(scene)) {
  const int slots = scene_.body_slots;
  has_body_.assign(slots, 0);
  for (const SceneBody& b : scene_.bodies) {
    if (b.index < 1 || b.index > slots) throw std::invalid_argument("World: body index outside the slots");
    has_body_[b.index - 1] = 1;
  }
  // Every shape in one array: the obstacles' (their world poses are fixed), then each body's.
  std::vector<std::size_t> first_obstacle_shape;
  for (const Obstacle& o : scene_.obstacles) {
    first_obstacle_shape.push_back(shapes_.size());
    for (const PlacedShape& s : o.shapes) {
      shapes_.push_back({s.shape, s.X_FS, s.shape.bounding_radius()});
      X_WS_.push_back(s.X_FS);
    }
  }
  first_shape_.assign(slots + 1, shapes_.size());
  sphere_centre_C_.assign(slots, Vec3::Zero());
  sphere_radius_.assign(slots, 0.0);
  sphere_centre_W_.assign(slots, Vec3::Zero());
  for (int k = 0; k < slots; ++k) {
    first_shape_[k] = shapes_.size();
    const SceneBody* body = scene_.body(k + 1);
    if (!body || body->shapes.empty()) continue;
    // A sphere holding the body's shapes: about the mean of their origins.
    Vec3 centre = Vec3::Zero();
    for (const PlacedShape& s : body->shapes) centre += s.X_FS.p;
    centre /= static_cast<double>(body->shapes.size());
    double radius = 0.0;
    for (const PlacedShape& s : body->shapes) {
      shapes_.push_back({s.shape, s.X_FS, s.shape.bounding_radius()});
      radius = std::max(radius, (s.X_FS.p - centre).norm() + s.shape.bounding_radius());
    }
    sphere_centre_C_[k] = centre;
    sphere_radius_[k] = radius;
  }
  first_shape_[slots] = shapes_.size();
  X_WS_.resize(shapes_.size());
  bodies_.assign(slots, BodyContacts{});

  // Every pair of shapes that may touch, decided once: obstacles against bodies, then bodies
  // against bodies of higher index. A is the obstacle or the lower body; normals point A -> B.
  // Two bodies form one group; an obstacle forms one per shape (its bounds are the shape's).
  const auto add_group = [&](int body_a, int obstacle_a, int body_b, std::size_t first_a, std::size_t end_a) {
    Group g{body_a, obstacle_a, body_b, pairs_.size(), pairs_.size()};
    for (std::size_t sa = first_a; sa < end_a; ++sa)
      for (std::size_t sb = first_shape_[body_b - 1]; sb < first_shape_[body_b]; ++sb) pairs_.push_back({sa, sb});
    g.end_pair = pairs_.size();
    if (g.end_pair > g.first_pair) groups_.push_back(g);
  };
  for (const SceneBody& b : scene_.bodies)
    for (std::size_t o = 0; o < scene_.obstacles.size(); ++o) {
      if (scene_.ignored_obstacle_pairs.count({b.index, o})) continue;
      for (std::size_t sa = 0; sa < scene_.obstacles[o].shapes.size(); ++sa)
        add_group(0, static_cast<int>(o), b.index, first_obstacle_shape[o] + sa, first_obstacle_shape[o] + sa + 1);
    }
  for (const SceneBody& a : scene_.bodies)
    for (const SceneBody& b : scene_.bodies) {
      if (b.index <= a.index || scene_.ignored_body_pairs.count({a.index, b.index})) continue;
      add_group(a.index, -1, b.index, first_shape_[a.index - 1], first_shape_[a.index]);
    }
  // Room for every pair's points, so that an evaluation allocates nothing.
  std::size_t points = 0;
  for (Pair& pair : pairs_) {
    pair.first_point = points;
    pair.capacity = most_points(shapes_[pair.shape_a].shape, shapes_[pair.shape_b].shape);
    points += pair.capacity;
  }
  points_.resize(points);
  contacts_.reserve(points);
  speculative_.reserve(points);
  scratch_.reserve(16);
  last_X_WC_.resize(slots);
  moved_.assign(slots, 1);
}

void World::set_speculative_margin(double margin) {
  if (!(margin >= 0.0 && std::isfinite(margin))) throw std::invalid_argument("World: the speculative margin must be >= 0");
  if (margin != margin_) evaluated_ = false;  // pairs kept from the last call used the old one
  margin_ = margin;
}

void World::evaluate(const std::vector<BodyMotion>& motions, const ContactLaw& law) {
  const int slots = scene_.body_slots;
  if (static_cast<int>(motions.size()) != slots)
    throw std::invalid_argument("World::evaluate: " + std::to_string(motions.size()) + " motions for " +
                                std::to_string(slots) + " body slots");
  for (int k = 0; k < slots; ++k) {
    bodies_[k] = BodyContacts{};
    if (!has_body_[k]) continue;
    // Bit for bit, not ==: -0.0 and 0.0 may round differently further on.
    const Pose& X_WC = motions[k].X_WC;
    moved_[k] = !evaluated_ || std::memcmp(&X_WC, &last_X_WC_[k], sizeof(Pose)) != 0;
    if (!moved_[k]) continue;
    last_X_WC_[k] = X_WC;
    for (std::size_t s = first_shape_[k]; s < first_shape_[k + 1]; ++s) X_WS_[s] = X_WC * shapes_[s].X_FS;
    sphere_centre_W_[k] = X_WC.transform_point(sphere_centre_C_[k]);
  }
  // A call that throws below leaves no pair's points half updated: they are only trusted again
  // once this one has finished.
  evaluated_ = false;
  contacts_.clear();
  speculative_.clear();
  const double bounds_margin = kBoundsMargin + margin_;
  max_depth_ = total_normal_force_ = elastic_energy_ = dissipated_power_ = 0.0;
  narrow_phase_count_ = unchanged_pair_count_ = 0;

  // Forces and moments about each CoM, summed in W, turned into C at the end.
  std::vector<BodyContacts>& out = bodies_;
  const auto point_velocity = [&](int body, const Vec3& p_W) -> Vec3 {
    if (body == 0) return Vec3::Zero();
    const BodyMotion& m = motions[body - 1];
    return m.X_WC.R * m.v_C + (m.X_WC.R * m.w_C).cross(p_W - m.X_WC.p);
  };
  const auto apply = [&](int body, const Vec3& p_W, const Vec3& f_W, const ContactPoint& c, double f_n) {
    BodyContacts& b = out[body - 1];
    b.W_C.force += f_W;
    b.W_C.moment += (p_W - motions[body - 1].X_WC.p).cross(f_W);
    b.contacts += 1;
    b.max_depth = std::max(b.max_depth, c.depth);
    b.normal_force += f_n;
  };

  for (Group& g : groups_) {
    if (!moved_[g.body_b - 1] && (g.body_a == 0 || !moved_[g.body_a - 1])) {
      // Neither side moved: the pairs keep their points.
      unchanged_pair_count_ += g.end_pair - g.first_pair;
    } else {
      // Broad phase, first for the whole group: B's bounding sphere against the obstacle shape
      // (in closed form) or against A's bounding sphere.
      bool apart;
      const Shape ball_b = Shape::sphere(sphere_radius_[g.body_b - 1]);
      const Pose X_W_ball_b{Mat3::Identity(), sphere_centre_W_[g.body_b - 1]};
      if (g.body_a == 0) {
        const std::size_t a = pairs_[g.first_pair].shape_a;
        g.separating_axis = separating_axis(shapes_[a].shape, X_WS_[a], ball_b, X_W_ball_b, bounds_margin, g.separating_axis);
        apart = !g.separating_axis.isZero(0.0);
      } else {
        apart = (sphere_centre_W_[g.body_b - 1] - sphere_centre_W_[g.body_a - 1]).norm() >
                sphere_radius_[g.body_b - 1] + sphere_radius_[g.body_a - 1] + bounds_margin;
      }
      // Then each pair: bounding spheres (a plane has none), then the closed-form gaps along
      // the candidate axes, the last separating one first; the narrow phase for the rest.
      for (std::size_t p = g.first_pair; p < g.end_pair; ++p) {
        Pair& pair = pairs_[p];
        const bool touched_before = pair.point_count > 0;
        pair.point_count = 0;
        if (apart) continue;
        const ShapeSlot& a = shapes_[pair.shape_a];
        const ShapeSlot& b = shapes_[pair.shape_b];
        const Pose& X_WA = X_WS_[pair.shape_a];
        const Pose& X_WB = X_WS_[pair.shape_b];
        if (a.shape.type != Shape::Type::plane &&
            (X_WB.p - X_WA.p).norm() > a.bounding_radius + b.bounding_radius + bounds_margin)
          continue;
        // A pair that touched at the last call (no axis kept it apart) most likely still does:
        // straight to the narrow phase, which decides in any case.
        const bool touched = pair.separating_axis.isZero(0.0) && touched_before;
        if (!touched) {
          pair.separating_axis = separating_axis(a.shape, X_WA, b.shape, X_WB, bounds_margin, pair.separating_axis);
          if (!pair.separating_axis.isZero(0.0)) continue;
        }
        ++narrow_phase_count_;
        scratch_.clear();
        // An obstacle's box face acts as a plane for what lies over it (box_face_contacts: line
        // and face contacts get a point per feature, where GJK/EPA gives one somewhere on
        // them). Between two moving bodies the points stay GJK/EPA's single deepest one.
        const bool face = g.body_a == 0 && a.shape.type == Shape::Type::box && b.shape.type != Shape::Type::sphere &&
                          box_face_contacts(a.shape, X_WA, b.shape, X_WB, scratch_, margin_);
        if (!face) collide(a.shape, X_WA, b.shape, X_WB, scratch_, margin_);
        if (scratch_.size() > pair.capacity) throw std::logic_error("World: more contact points than a pair can have");
        std::copy(scratch_.begin(), scratch_.end(), points_.begin() + static_cast<std::ptrdiff_t>(pair.first_point));
        pair.point_count = scratch_.size();
      }
    }
    for (std::size_t p = g.first_pair; p < g.end_pair; ++p) {
      const Pair& pair = pairs_[p];
      for (std::size_t i = 0; i < pair.point_count; ++i) {
        const ContactPoint& c = points_[pair.first_point + i];
        if (!(c.depth > 0.0)) {
          speculative_.push_back({g.body_a, g.obstacle_a, g.body_b, c, ContactForce{}});
          continue;
        }
        const Vec3 v_rel = point_velocity(g.body_b, c.point_W) - point_velocity(g.body_a, c.point_W);
        const ContactForce f = contact_force(law, c.depth, c.normal_W, v_rel);
        apply(g.body_b, c.point_W, f.force_on_B, c, f.normal_force);
        if (g.body_a != 0) apply(g.body_a, c.point_W, -f.force_on_B, c, f.normal_force);
        contacts_.push_back({g.body_a, g.obstacle_a, g.body_b, c, f});
        max_depth_ = std::max(max_depth_, c.depth);
        total_normal_force_ += f.normal_force;
        elastic_energy_ += f.elastic_energy;
        dissipated_power_ += f.dissipated_power;
      }
    }
  }
  for (int k = 0; k < slots; ++k) {
    if (!has_body_[k]) continue;
    const Mat3& R = motions[k].X_WC.R;
    out[k].W_C.force = R.transpose() * out[k].W_C.force;
    out[k].W_C.moment = R.transpose() * out[k].W_C.moment;
  }
  evaluated_ = true;
}

}  // namespace lwr::contact
