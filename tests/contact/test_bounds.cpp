// The broad phase's closed forms against the support functions and against GJK/EPA
// (signed_distance) on random configurations: half-widths are the support function, every gap
// is a lower bound of the signed distance (so a pair it separates cannot touch), and it is
// exact where it should be (a sphere against anything, anything against a plane).
#include <gtest/gtest.h>

#include <random>

#include "lwr/contact/bounds.hpp"
#include "lwr/contact/collide.hpp"
#include "lwr/contact/distance.hpp"
#include "shape_samples.hpp"

namespace lwr::contact {
namespace {

const std::vector<Shape>& solids() {
  static const std::vector<Shape> shapes = {Shape::sphere(0.07), Shape::capsule(0.05, 0.2), Shape::cylinder(0.07, 0.208),
                                            Shape::box(Vec3(0.1, 0.2, 0.15)), Shape::cylinder(0.04, 0.05),
                                            Shape::box(Vec3(0.8, 1.2, 0.04))};
  return shapes;
}

TEST(Bounds, HalfWidthIsTheSupportFunctionAboutTheCentre) {
  std::mt19937 rng(11);
  for (const Shape& s : solids())
    for (int i = 0; i < 200; ++i) {
      const Pose X = testing::random_pose(rng, 0.5);
      const Vec3 n = testing::random_unit(rng);
      SCOPED_TRACE(to_string(s.type) + " #" + std::to_string(i));
      EXPECT_NEAR(half_width(s, X, n), testing::support_value(s, X, n) - n.dot(X.p), 1e-14);
      EXPECT_NEAR(half_width(s, X, n), testing::support_value(s, X, -n) + n.dot(X.p), 1e-14);  // symmetric
    }
  EXPECT_EQ(half_width(Shape::plane(), Pose::Identity(), Vec3::UnitZ()), std::numeric_limits<double>::infinity());
}

// For every pair of types, in random poses from deep overlap to well apart: the gap along any
// axis (random ones, and the normal GJK/EPA found) is at most the signed distance, and along
// that normal it is the signed distance itself when the shapes are apart (then the normal is
// the direction between the nearest points). Tolerance: the narrow phase's. Apart, GJK reports
// |v|, an upper bound of the distance, and the gap along its own normal is the lower bound it
// stopped at: they close to 1e-13 m where GJK meets its relative gap and to about 1.5e-9 m where
// it stops on rounding first (cylinders), hence 1e-8. Overlapping, a few micrometres on the
// ridges of h_K (see test_distance.cpp).
TEST(Bounds, EveryGapIsALowerBoundOfTheSignedDistance) {
  std::mt19937 rng(12);
  int apart = 0, overlapping = 0;
  for (const Shape& a : solids())
    for (const Shape& b : solids())
      for (int i = 0; i < 40; ++i) {
        const Pose X_A = testing::random_pose(rng, 0.15), X_B = testing::random_pose(rng, 0.3);
        const Proximity p = signed_distance(a, X_A, b, X_B);
        SCOPED_TRACE(to_string(a.type) + " vs " + to_string(b.type) + " #" + std::to_string(i));
        const double tolerance = p.distance > 0.0 ? 1e-8 : 5e-6;
        for (int k = 0; k < 20; ++k) EXPECT_LE(gap_along(a, X_A, b, X_B, testing::random_unit(rng)), p.distance + tolerance);
        const double along_normal = gap_along(a, X_A, b, X_B, p.normal_W);
        EXPECT_LE(along_normal, p.distance + tolerance);
        if (p.distance > 0.0) {
          EXPECT_NEAR(along_normal, p.distance, 1e-8);
          ++apart;
        } else {
          ++overlapping;
        }
      }
  EXPECT_GT(apart, 300);
  EXPECT_GT(overlapping, 250);
}

// separating_axis only ever separates pairs that are apart by more than its margin, for any
// margin and any hint; and for a sphere against any shape its candidate is the exact
// direction, so a margin just below the distance still finds an axis.
TEST(Bounds, SeparatingAxisSeparatesOnlyPairsApartByTheMargin) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> margin_of(0.0, 0.05);
  int separated = 0, exact_cases = 0;
  for (const Shape& a : solids())
    for (const Shape& b : solids())
      for (int i = 0; i < 60; ++i) {
        const Pose X_A = testing::random_pose(rng, 0.2), X_B = testing::random_pose(rng, 0.4);
        const double d = signed_distance(a, X_A, b, X_B).distance;
        const double margin = margin_of(rng);
        const Vec3 hint = i % 3 == 0 ? Vec3::Zero() : testing::random_unit(rng);
        SCOPED_TRACE(to_string(a.type) + " vs " + to_string(b.type) + " #" + std::to_string(i) + ", distance " +
                     std::to_string(d) + ", margin " + std::to_string(margin));
        const Vec3 axis = separating_axis(a, X_A, b, X_B, margin, hint);
        if (!axis.isZero(0.0)) {
          ++separated;
          EXPECT_NEAR(axis.norm(), 1.0, 1e-12);
          EXPECT_GT(gap_along(a, X_A, b, X_B, axis), margin);
          EXPECT_GT(d, margin - 1e-9);
        }
        const bool sphere_pair = a.type == Shape::Type::sphere || b.type == Shape::Type::sphere;
        if (sphere_pair && d > 1e-6) {
          ++exact_cases;
          EXPECT_FALSE(separating_axis(a, X_A, b, X_B, d - 1e-9, Vec3::Zero()).isZero(0.0));
        }
      }
  EXPECT_GT(separated, 400);
  EXPECT_GT(exact_cases, 100);
}

// Boxes apart are always separated by some candidate (the separating-axis theorem's 15 axes
// are among them), and a hint that separates is taken as it is.
TEST(Bounds, BoxesApartAreAlwaysSeparatedAndAHintIsTriedFirst) {
  std::mt19937 rng(14);
  const Shape a = Shape::box(Vec3(0.1, 0.2, 0.15)), b = Shape::box(Vec3(0.3, 0.05, 0.1));
  int apart = 0;
  for (int i = 0; i < 500; ++i) {
    const Pose X_A = testing::random_pose(rng, 0.2), X_B = testing::random_pose(rng, 0.3);
    if (signed_distance(a, X_A, b, X_B).distance <= 1e-6) continue;
    ++apart;
    const Vec3 axis = separating_axis(a, X_A, b, X_B, 0.0, Vec3::Zero());
    ASSERT_FALSE(axis.isZero(0.0));
    EXPECT_LT((separating_axis(a, X_A, b, X_B, 0.0, axis) - axis).norm(), 1e-15);
  }
  EXPECT_GT(apart, 100);
}

// Against a plane the height is exact: the lowest point of the shape (its support against the
// normal), and where the shape reaches below, minus the depth of its deepest contact feature.
TEST(Bounds, HeightAbovePlaneIsExact) {
  std::mt19937 rng(15);
  const Pose X_WP = testing::random_pose(rng, 0.1);
  const Vec3 n = X_WP.R.col(2);
  for (const Shape& s : solids())
    for (int i = 0; i < 200; ++i) {
      const Pose X = testing::random_pose(rng, 0.3);
      SCOPED_TRACE(to_string(s.type) + " #" + std::to_string(i));
      const double height = height_above_plane(X_WP, s, X);
      EXPECT_NEAR(height, -testing::support_value(s, X, -n) - n.dot(X_WP.p), 1e-14);
      std::vector<ContactPoint> points;
      collide_with_plane(X_WP, s, X, points);
      double deepest = 0.0;
      for (const ContactPoint& c : points) deepest = std::max(deepest, c.depth);
      if (height < 0.0) EXPECT_NEAR(deepest, -height, 1e-12);
      else EXPECT_TRUE(points.empty());
      const Vec3 axis = separating_axis(Shape::plane(), X_WP, s, X, 1e-6, Vec3::Zero());
      EXPECT_EQ(axis.isZero(0.0), !(height > 1e-6));
    }
}

TEST(Bounds, APlaneMustComeFirst) {
  EXPECT_THROW(separating_axis(Shape::sphere(0.1), Pose::Identity(), Shape::plane(), Pose::Identity(), 0.0, Vec3::Zero()),
               std::invalid_argument);
}

}  // namespace
}  // namespace lwr::contact
