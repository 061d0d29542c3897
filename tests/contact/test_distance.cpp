#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "lwr/contact/distance.hpp"
#include "shape_samples.hpp"

namespace lwr::contact {
namespace {

Pose at(double x, double y, double z) { return Pose{Mat3::Identity(), Vec3(x, y, z)}; }
Pose rotated(const Vec3& axis, double angle, const Vec3& p) {
  return Pose{physics::rotation_about(axis.normalized(), angle), p};
}

/// The witnesses agree with the distance and the normal, whichever the sign.
void expect_consistent(const Proximity& r, double tolerance) {
  EXPECT_NEAR(r.normal_W.norm(), 1.0, 1e-12);
  const Vec3 gap = r.point_B_W - r.point_A_W;  // = distance * normal
  EXPECT_NEAR((gap - r.distance * r.normal_W).norm(), 0.0, tolerance);
}

TEST(SignedDistance, SpheresApartAndOverlappingAreExact) {
  const Shape a = Shape::sphere(0.1), b = Shape::sphere(0.2);
  Proximity r = signed_distance(a, at(0, 0, 0), b, at(0.5, 0, 0));
  EXPECT_NEAR(r.distance, 0.2, 1e-15);
  EXPECT_TRUE(r.normal_W.isApprox(Vec3::UnitX()));
  EXPECT_TRUE(r.point_A_W.isApprox(Vec3(0.1, 0, 0)));
  EXPECT_TRUE(r.point_B_W.isApprox(Vec3(0.3, 0, 0)));
  r = signed_distance(a, at(0, 0, 0), b, at(0, 0.25, 0));
  EXPECT_NEAR(r.distance, -0.05, 1e-15);
  EXPECT_TRUE(r.normal_W.isApprox(Vec3::UnitY()));
  expect_consistent(r, 1e-15);
}

TEST(SignedDistance, ConcentricSpheresOverlapByBothRadii) {
  const Proximity r = signed_distance(Shape::sphere(0.1), at(1, 2, 3), Shape::sphere(0.2), at(1, 2, 3));
  EXPECT_NEAR(r.distance, -0.3, 1e-15);  // cores that coincide: the radii, exactly
  expect_consistent(r, 1e-15);
}

TEST(SignedDistance, SphereAgainstBoxFaceEdgeAndCorner) {
  const Shape box = Shape::box(Vec3(0.2, 0.2, 0.2));
  const Shape ball = Shape::sphere(0.05);
  // Face: 0.02 m into the top face.
  Proximity r = signed_distance(box, at(0, 0, 0), ball, at(0.03, -0.04, 0.13));
  EXPECT_NEAR(r.distance, -0.02, 1e-12);
  EXPECT_TRUE(r.normal_W.isApprox(Vec3::UnitZ(), 1e-9));
  // Edge: centre diagonally off the edge x = z = 0.1.
  r = signed_distance(box, at(0, 0, 0), ball, at(0.1 + 0.03, 0.0, 0.1 + 0.03));
  EXPECT_NEAR(r.distance, std::sqrt(2.0) * 0.03 - 0.05, 1e-12);
  EXPECT_TRUE(r.normal_W.isApprox(Vec3(1, 0, 1).normalized(), 1e-9));
  // Corner, apart.
  r = signed_distance(box, at(0, 0, 0), ball, at(0.2, 0.2, 0.2));
  EXPECT_NEAR(r.distance, std::sqrt(3.0) * 0.1 - 0.05, 1e-12);
  expect_consistent(r, 1e-12);
}

TEST(SignedDistance, SphereCentreInsideABoxIsADeepPenetration) {
  // The sphere's core (its centre) is inside: EPA; nearest face is +y, 0.01 away.
  const Proximity r = signed_distance(Shape::box(Vec3(0.4, 0.2, 0.4)), at(0, 0, 0), Shape::sphere(0.05), at(0.0, 0.09, 0.05));
  EXPECT_NEAR(r.distance, -(0.01 + 0.05), 1e-9);
  EXPECT_TRUE(r.normal_W.isApprox(Vec3::UnitY(), 1e-9));
  expect_consistent(r, 1e-9);
}

TEST(SignedDistance, AlignedBoxesOverlapByTheirFaceGap) {
  // The Newton's-cradle blocks: 0.1 m cubes whose centres are 0.097 m apart along x.
  const Shape cube = Shape::box(Vec3(0.1, 0.1, 0.1));
  const Proximity r = signed_distance(cube, at(-0.097, 0, 0), cube, at(0, 0.01, -0.02));
  EXPECT_NEAR(r.distance, -0.003, 1e-12);
  EXPECT_NEAR(r.normal_W.x(), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(r.normal_W.y()) + std::abs(r.normal_W.z()), 0.0, 1e-12);
  expect_consistent(r, 1e-12);
  const Proximity apart = signed_distance(cube, at(-0.15, 0, 0), cube, at(0, 0, 0));
  EXPECT_NEAR(apart.distance, 0.05, 1e-12);
}

TEST(SignedDistance, CrossedCapsulesAreExact) {
  const Shape capsule = Shape::capsule(0.05, 1.0);
  const Pose along_x = rotated(Vec3::UnitY(), M_PI / 2, Vec3(0, 0, 0));
  const Pose along_y = rotated(Vec3::UnitX(), M_PI / 2, Vec3(0.2, 0.1, 0.08));
  const Proximity r = signed_distance(capsule, along_x, capsule, along_y);
  EXPECT_NEAR(r.distance, 0.08 - 0.1, 1e-12);
  EXPECT_TRUE(r.normal_W.isApprox(Vec3::UnitZ(), 1e-9));
  EXPECT_TRUE(r.point_A_W.isApprox(Vec3(0.2, 0, 0.05), 1e-9));
}

TEST(SignedDistance, CylinderLyingOnABox) {
  const Proximity r = signed_distance(Shape::box(Vec3(1, 1, 0.1)), at(0, 0, -0.05), Shape::cylinder(0.07, 0.2),
                                      rotated(Vec3::UnitX(), M_PI / 2, Vec3(0.1, 0.2, 0.068)));
  EXPECT_NEAR(r.distance, -0.002, 1e-9);
  EXPECT_TRUE(r.normal_W.isApprox(Vec3::UnitZ(), 1e-9));
  expect_consistent(r, 1e-9);
}

TEST(SignedDistance, SwappingTheShapesFlipsTheNormal) {
  std::mt19937 rng(3);
  const Shape a = Shape::cylinder(0.07, 0.2), b = Shape::box(Vec3(0.1, 0.15, 0.2));
  for (int i = 0; i < 100; ++i) {
    const Pose X_A = testing::random_pose(rng, 0.1), X_B = testing::random_pose(rng, 0.1);
    const Proximity ab = signed_distance(a, X_A, b, X_B);
    const Proximity ba = signed_distance(b, X_B, a, X_A);
    EXPECT_NEAR(ab.distance, ba.distance, 5e-6);
    if (std::abs(ab.distance) > 1e-6) {
      EXPECT_GT(-ab.normal_W.dot(ba.normal_W), 0.999);
    }
  }
}

// Every pair of shape types in random poses (about half of them overlapping), against the
// support functions alone: h_K(normal) = -distance (the normal attains the bound), no sampled
// direction does better than -distance (it is the minimum), and the witness points are the
// shapes' supports along the normal (they lie on the surfaces facing each other).
// Tolerance: -distance <= min h_K <= h_K(normal) (GJK's point and EPA's face lie in K), so
// the gap between the last two bounds the distance error. Where the normal meets a ridge of
// h_K (a cylinder's rim, a capsule's end) h_K grows linearly with the direction error, which
// leaves up to a few micrometres; elsewhere it is below a nanometre.
TEST(SignedDistance, IsTheMinimumOfTheMinkowskiSupportForEveryPair) {
  std::mt19937 rng(4);
  const std::vector<Shape> shapes = {Shape::sphere(0.07), Shape::capsule(0.05, 0.2), Shape::cylinder(0.07, 0.2),
                                     Shape::box(Vec3(0.1, 0.2, 0.15))};
  int overlapping = 0, apart = 0;
  for (const Shape& a : shapes)
    for (const Shape& b : shapes)
      for (int i = 0; i < 25; ++i) {
        const Pose X_A = testing::random_pose(rng, 0.12), X_B = testing::random_pose(rng, 0.12);
        const Proximity r = signed_distance(a, X_A, b, X_B);
        SCOPED_TRACE(to_string(a.type) + " vs " + to_string(b.type) + " #" + std::to_string(i));
        EXPECT_TRUE(r.converged);
        EXPECT_NEAR(testing::minkowski_support(a, X_A, b, X_B, r.normal_W), -r.distance, 5e-6);
        EXPECT_GE(testing::sampled_min_support(a, X_A, b, X_B), -r.distance - 1e-9);
        expect_consistent(r, 1e-9);
        EXPECT_NEAR(r.normal_W.dot(r.point_A_W), testing::support_value(a, X_A, r.normal_W), 5e-6);
        EXPECT_NEAR(-r.normal_W.dot(r.point_B_W), testing::support_value(b, X_B, -r.normal_W), 5e-6);
        (r.distance < 0 ? overlapping : apart) += 1;
      }
  EXPECT_GT(overlapping, 80);
  EXPECT_GT(apart, 80);
}

TEST(SignedDistance, SphereAndCapsuleAgreeWithThePointSegmentDistance) {
  std::mt19937 rng(8);
  const Shape ball = Shape::sphere(0.07), capsule = Shape::capsule(0.05, 0.2);
  for (int i = 0; i < 200; ++i) {
    const Pose X_A = testing::random_pose(rng, 0.12), X_B = testing::random_pose(rng, 0.12);
    const Vec3 p0 = X_B.transform_point(Vec3(0, 0, -0.1)), p1 = X_B.transform_point(Vec3(0, 0, 0.1));
    const double t = std::clamp((X_A.p - p0).dot(p1 - p0) / (p1 - p0).squaredNorm(), 0.0, 1.0);
    const double expected = (p0 + t * (p1 - p0) - X_A.p).norm() - 0.12;
    EXPECT_NEAR(signed_distance(ball, X_A, capsule, X_B).distance, expected, 1e-12);
  }
}

// The closed form the contact points use for a sphere and a box, against GJK/EPA in random
// poses: apart, overlapping with the centre outside the box (GJK on the cores, exact), and
// with the centre inside (EPA, to its 1e-10 m tolerance; its normal is a face normal).
TEST(SignedDistance, SphereAgainstBoxInClosedFormAgreesWithGjkEpa) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> radius(0.01, 0.1), edge(0.04, 0.4);
  int apart = 0, outside = 0, inside = 0;
  for (int i = 0; i < 3000; ++i) {
    const Shape box = Shape::box(Vec3(edge(rng), edge(rng), edge(rng)));
    const Shape ball = Shape::sphere(radius(rng));
    const Pose X_box = testing::random_pose(rng, 0.05), X_ball = testing::random_pose(rng, 0.2);
    const Proximity closed = sphere_box_distance(ball, X_ball, box, X_box);
    const Proximity gjk = signed_distance(ball, X_ball, box, X_box);
    SCOPED_TRACE("#" + std::to_string(i) + ": distance " + std::to_string(gjk.distance));
    const Vec3 centre_B = X_box.R.transpose() * (X_ball.p - X_box.p);
    const bool centre_inside = (centre_B.cwiseAbs().array() <= box.half_extents.array()).all();
    const double tolerance = centre_inside ? 1e-9 : 1e-12;
    EXPECT_NEAR(closed.distance, gjk.distance, tolerance);
    EXPECT_NEAR((closed.normal_W - gjk.normal_W).norm(), 0.0, 1e-9);
    EXPECT_NEAR((0.5 * (closed.point_A_W + closed.point_B_W) - 0.5 * (gjk.point_A_W + gjk.point_B_W)).norm(), 0.0, tolerance);
    expect_consistent(closed, 1e-12);
    (centre_inside ? inside : closed.distance < 0.0 ? outside : apart) += 1;
  }
  EXPECT_GT(apart, 300);
  EXPECT_GT(outside, 300);
  EXPECT_GT(inside, 300);
}

TEST(SignedDistance, CoaxialCylindersOverlapByTheirShorterExit) {
  // Radii 0.1 and 0.2, one inside the other: pushing the short one out along the axis takes
  // 0.15 + 0.05 - 0.05 = 0.15 m, sideways 0.1 + 0.2 = 0.3 m.
  const Proximity r = signed_distance(Shape::cylinder(0.1, 0.3), at(1, 2, 3), Shape::cylinder(0.2, 0.1), at(1, 2, 3.05));
  EXPECT_NEAR(r.distance, -0.15, 1e-9);
  EXPECT_TRUE(r.normal_W.isApprox(Vec3::UnitZ(), 1e-9));
}

TEST(SignedDistance, CrossingCapsuleCoresStillGiveADirection) {
  const Shape capsule = Shape::capsule(0.05, 1.0);
  const Proximity r = signed_distance(capsule, rotated(Vec3::UnitY(), M_PI / 2, Vec3::Zero()), capsule,
                                      rotated(Vec3::UnitX(), M_PI / 2, Vec3::Zero()));
  EXPECT_NEAR(r.distance, -0.1, 1e-15);
  EXPECT_NEAR(std::abs(r.normal_W.z()), 1.0, 1e-12);  // perpendicular to both axes
}

}  // namespace
}  // namespace lwr::contact
