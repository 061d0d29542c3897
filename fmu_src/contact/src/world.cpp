#include "lwr/contact/world.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "lwr/contact/bounds.hpp"

namespace lwr::contact {
namespace {

/// The most contact points collide() gives for a pair (see collide.hpp): a point per feature
/// against a plane, one point for two convex shapes.
std::size_t most_points(const Shape& a, const Shape& b) {
  if (a.type != Shape::Type::plane) return 1;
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
  body_of_slot_.assign(slots, nullptr);
  first_shape_.assign(slots + 1, 0);
  for (const SceneBody& b : scene_.bodies) {
    if (b.index < 1 || b.index > slots) throw std::invalid_argument("World: body index outside the slots");
    body_of_slot_[b.index - 1] = &b;
  }
  for (int k = 0; k < slots; ++k)
    first_shape_[k + 1] = first_shape_[k] + (body_of_slot_[k] ? body_of_slot_[k]->shapes.size() : 0);
  X_WS_.resize(first_shape_[slots]);
  bodies_.assign(slots, BodyContacts{});

  // Every pair of shapes that may touch, decided once: obstacles against bodies, then bodies
  // against bodies of higher index. A is the obstacle or the lower body; normals point A -> B.
  for (const SceneBody& b : scene_.bodies) {
    for (std::size_t o = 0; o < scene_.obstacles.size(); ++o) {
      if (scene_.ignored_obstacle_pairs.count({b.index, o})) continue;
      for (std::size_t sa = 0; sa < scene_.obstacles[o].shapes.size(); ++sa)
        for (std::size_t sb = 0; sb < b.shapes.size(); ++sb)
          pairs_.push_back({0, static_cast<int>(o), sa, b.index, sb});
    }
  }
  for (const SceneBody& a : scene_.bodies)
    for (const SceneBody& b : scene_.bodies) {
      if (b.index <= a.index || scene_.ignored_body_pairs.count({a.index, b.index})) continue;
      for (std::size_t sa = 0; sa < a.shapes.size(); ++sa)
        for (std::size_t sb = 0; sb < b.shapes.size(); ++sb) pairs_.push_back({a.index, -1, sa, b.index, sb});
    }
  // Room for every pair's points, so that an evaluation allocates nothing.
  std::size_t points = 0;
  for (Pair& pair : pairs_) {
    const Shape& a = pair.body_a == 0 ? scene_.obstacles[pair.obstacle_a].shapes[pair.shape_a].shape
                                      : body_of_slot_[pair.body_a - 1]->shapes[pair.shape_a].shape;
    pair.first_point = points;
    pair.capacity = most_points(a, body_of_slot_[pair.body_b - 1]->shapes[pair.shape_b].shape);
    points += pair.capacity;
  }
  points_.resize(points);
  contacts_.reserve(points);
  scratch_.reserve(16);
  last_X_WC_.resize(slots);
  moved_.assign(slots, 1);
}

void World::evaluate(const std::vector<BodyMotion>& motions, const ContactLaw& law) {
  const int slots = scene_.body_slots;
  if (static_cast<int>(motions.size()) != slots)
    throw std::invalid_argument("World::evaluate: " + std::to_string(motions.size()) + " motions for " +
                                std::to_string(slots) + " body slots");
  for (int k = 0; k < slots; ++k) {
    bodies_[k] = BodyContacts{};
    if (!body_of_slot_[k]) continue;
    // Bit for bit, not ==: -0.0 and 0.0 may round differently further on.
    const Pose& X_WC = motions[k].X_WC;
    moved_[k] = !evaluated_ || std::memcmp(&X_WC, &last_X_WC_[k], sizeof(Pose)) != 0;
    if (!moved_[k]) continue;
    last_X_WC_[k] = X_WC;
    const auto& shapes = body_of_slot_[k]->shapes;
    for (std::size_t s = 0; s < shapes.size(); ++s) X_WS_[first_shape_[k] + s] = X_WC * shapes[s].X_FS;
  }
  // A call that throws below leaves no pair's points half updated: they are only trusted again
  // once this one has finished.
  evaluated_ = false;
  contacts_.clear();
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

  for (Pair& pair : pairs_) {
    if (pair.known && !moved_[pair.body_b - 1] && (pair.body_a == 0 || !moved_[pair.body_a - 1])) {
      ++unchanged_pair_count_;
    } else {
      pair.known = false;
      pair.point_count = 0;
      const PlacedShape& b = body_of_slot_[pair.body_b - 1]->shapes[pair.shape_b];
      const Pose& X_WB = X_WS_[first_shape_[pair.body_b - 1] + pair.shape_b];
      const Shape* shape_a;
      const Pose* X_WA;
      if (pair.body_a == 0) {
        const PlacedShape& a = scene_.obstacles[pair.obstacle_a].shapes[pair.shape_a];
        shape_a = &a.shape;
        X_WA = &a.X_FS;
      } else {
        shape_a = &body_of_slot_[pair.body_a - 1]->shapes[pair.shape_a].shape;
        X_WA = &X_WS_[first_shape_[pair.body_a - 1] + pair.shape_a];
      }
      // Broad phase: bounding spheres (a plane has none), then the closed-form gaps along the
      // candidate axes, the last separating one first.
      const bool far = shape_a->type != Shape::Type::plane &&
                       (X_WB.p - X_WA->p).norm() > b.shape.bounding_radius() + shape_a->bounding_radius();
      if (!far) {
        pair.separating_axis = separating_axis(*shape_a, *X_WA, b.shape, X_WB, kBoundsMargin, pair.separating_axis);
        if (pair.separating_axis.isZero(0.0)) {
          ++narrow_phase_count_;
          scratch_.clear();
          collide(*shape_a, *X_WA, b.shape, X_WB, scratch_);
          if (scratch_.size() > pair.capacity) throw std::logic_error("World: more contact points than a pair can have");
          std::copy(scratch_.begin(), scratch_.end(), points_.begin() + static_cast<std::ptrdiff_t>(pair.first_point));
          pair.point_count = scratch_.size();
        }
      }
      pair.known = true;
    }
    for (std::size_t i = 0; i < pair.point_count; ++i) {
      const ContactPoint& c = points_[pair.first_point + i];
      const Vec3 v_rel = point_velocity(pair.body_b, c.point_W) - point_velocity(pair.body_a, c.point_W);
      const ContactForce f = contact_force(law, c.depth, c.normal_W, v_rel);
      apply(pair.body_b, c.point_W, f.force_on_B, c, f.normal_force);
      if (pair.body_a != 0) apply(pair.body_a, c.point_W, -f.force_on_B, c, f.normal_force);
      contacts_.push_back({pair.body_a, pair.obstacle_a, pair.body_b, c, f});
      max_depth_ = std::max(max_depth_, c.depth);
      total_normal_force_ += f.normal_force;
      elastic_energy_ += f.elastic_energy;
      dissipated_power_ += f.dissipated_power;
    }
  }
  for (int k = 0; k < slots; ++k) {
    if (!body_of_slot_[k]) continue;
    const Mat3& R = motions[k].X_WC.R;
    out[k].W_C.force = R.transpose() * out[k].W_C.force;
    out[k].W_C.moment = R.transpose() * out[k].W_C.moment;
  }
  evaluated_ = true;
}

}  // namespace lwr::contact
