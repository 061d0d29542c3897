#include "lwr/contact/world.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace lwr::contact {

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
  contacts_.reserve(4 * pairs_.size());
  scratch_.reserve(16);
}

void World::evaluate(const std::vector<BodyMotion>& motions, const ContactLaw& law) {
  const int slots = scene_.body_slots;
  if (static_cast<int>(motions.size()) != slots)
    throw std::invalid_argument("World::evaluate: " + std::to_string(motions.size()) + " motions for " +
                                std::to_string(slots) + " body slots");
  for (int k = 0; k < slots; ++k) {
    bodies_[k] = BodyContacts{};
    if (!body_of_slot_[k]) continue;
    const auto& shapes = body_of_slot_[k]->shapes;
    for (std::size_t s = 0; s < shapes.size(); ++s) X_WS_[first_shape_[k] + s] = motions[k].X_WC * shapes[s].X_FS;
  }
  contacts_.clear();
  max_depth_ = total_normal_force_ = elastic_energy_ = dissipated_power_ = 0.0;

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

  for (const Pair& pair : pairs_) {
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
    // Broad phase: bounding spheres (a plane: the distance of B's sphere from it).
    const double reach = b.shape.bounding_radius();
    if (shape_a->type == Shape::Type::plane) {
      if (X_WA->R.col(2).dot(X_WB.p - X_WA->p) > reach) continue;
    } else if ((X_WB.p - X_WA->p).norm() > reach + shape_a->bounding_radius()) {
      continue;
    }
    scratch_.clear();
    collide(*shape_a, *X_WA, b.shape, X_WB, scratch_);
    for (const ContactPoint& c : scratch_) {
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
}

}  // namespace lwr::contact
