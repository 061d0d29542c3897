// Helpers shared by the contact tests: random poses and directions, and an independent
// signed distance from the support functions alone.
#pragma once

#include <cmath>
#include <limits>
#include <random>

#include "lwr/contact/shape.hpp"

namespace lwr::contact::testing {

inline Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 v;
  do v = Vec3(n(rng), n(rng), n(rng));
  while (v.norm() < 1e-6);
  return v.normalized();
}

inline Pose random_pose(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return Pose{q.toRotationMatrix(), Vec3(u(rng), u(rng), u(rng))};
}

/// The support function of the whole shape (core and margin) placed by X_WS: max over the
/// shape of d.x for the unit direction d.
inline double support_value(const Shape& s, const Pose& X_WS, const Vec3& d_W) {
  const Vec3 core = X_WS.transform_point(s.core_support(X_WS.R.transpose() * d_W));
  return d_W.dot(core) + s.margin();
}

/// h_K(u) = h_A(u) + h_B(-u), the support function of K = A - B (whole shapes).
inline double minkowski_support(const Shape& a, const Pose& X_WA, const Shape& b, const Pose& X_WB, const Vec3& u) {
  return support_value(a, X_WA, u) + support_value(b, X_WB, -u);
}

/// By duality the signed distance s of two convex shapes is -min over unit u of h_K(u), and
/// the minimising u is the normal from A to B, whether they are apart or overlap. This is an
/// upper bound of that minimum, found with no GJK in it: dense directions, then a shrinking
/// pattern search. (The search may stall on the ridges of h_K, so it only bounds the minimum:
/// a correct s satisfies -s <= this value.)
inline double sampled_min_support(const Shape& a, const Pose& X_WA, const Shape& b, const Pose& X_WB) {
  const auto h = [&](const Vec3& u) { return minkowski_support(a, X_WA, b, X_WB, u); };
  constexpr int kSamples = 4000;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  double best = std::numeric_limits<double>::infinity();
  Vec3 best_u = Vec3::UnitZ();
  for (int i = 0; i < kSamples; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / kSamples;
    const double r = std::sqrt(1.0 - z * z);
    const Vec3 u(r * std::cos(golden * i), r * std::sin(golden * i), z);
    const double value = h(u);
    if (value < best) {
      best = value;
      best_u = u;
    }
  }
  for (double step = 0.05; step > 1e-10; step *= 0.5) {
    bool improved = true;
    while (improved) {
      improved = false;
      const Vec3 e1 = best_u.unitOrthogonal();
      const Vec3 e2 = best_u.cross(e1);
      const Vec3 directions[8] = {e1, -e1, e2, -e2, (e1 + e2).normalized(), (e1 - e2).normalized(),
                                  (-e1 + e2).normalized(), (-e1 - e2).normalized()};
      for (const Vec3& d : directions) {
        const Vec3 u = (best_u + step * d).normalized();
        const double value = h(u);
        if (value < best - 1e-16) {
          best = value;
          best_u = u;
          improved = true;
        }
      }
    }
  }
  return best;
}

}  // namespace lwr::contact::testing
