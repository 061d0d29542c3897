#include <gtest/gtest.h>

#include <algorithm>

#include <random>

#include "lwr/contact/bounds.hpp"
#include "lwr/contact/collide.hpp"
#include "lwr/contact/distance.hpp"

namespace lwr::contact {
namespace {

Pose at(const Vec3& p) { return Pose{Mat3::Identity(), p}; }
Pose rotated(const Vec3& axis, double angle, const Vec3& p) { return Pose{physics::rotation_about(axis.normalized(), angle), p}; }

/// The floor z = 0 with its normal +z.
const Pose kFloor = Pose::Identity();

std::vector<ContactPoint> on_floor(const Shape& s, const Pose& X_WS) {
  std::vector<ContactPoint> out;
  collide(Shape::plane(), kFloor, s, X_WS, out);
  return out;
}

TEST(PlaneContacts, SphereTouchesAtItsLowestPoint) {
  const auto c = on_floor(Shape::sphere(0.1), at(Vec3(0.3, 0.4, 0.097)));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].depth, 0.003, 1e-15);
  EXPECT_EQ(c[0].normal_W, Vec3::UnitZ());
  EXPECT_TRUE(c[0].point_W.isApprox(Vec3(0.3, 0.4, -0.0015)));  // midway between the surfaces
  EXPECT_TRUE(on_floor(Shape::sphere(0.1), at(Vec3(0, 0, 0.1001))).empty());
}

TEST(PlaneContacts, BoxFlatOnThePlaneRestsOnFourCorners) {
  const auto c = on_floor(Shape::box(Vec3(0.2, 0.4, 0.1)), at(Vec3(1, 2, 0.049)));
  ASSERT_EQ(c.size(), 4u);
  Vec3 centre = Vec3::Zero();
  for (const auto& p : c) {
    EXPECT_NEAR(p.depth, 0.001, 1e-12);
    centre += p.point_W / 4.0;
  }
  EXPECT_TRUE(centre.isApprox(Vec3(1, 2, -0.0005), 1e-12));  // a symmetric support: no moment
}

TEST(PlaneContacts, TiltedBoxTouchesWithItsLowestCorner) {
  const Pose X = rotated(Vec3(1, 1, 0), 0.3, Vec3(0, 0, 0.1));
  const Shape box = Shape::box(Vec3(0.2, 0.2, 0.2));
  const auto c = on_floor(box, X);
  ASSERT_EQ(c.size(), 1u);
  const Proximity exact = signed_distance(Shape::box(Vec3(10, 10, 1)), at(Vec3(0, 0, -0.5)), box, X);
  EXPECT_NEAR(c[0].depth, -exact.distance, 1e-9);
}

TEST(PlaneContacts, CapsuleLyingDownTouchesAtBothEnds) {
  const auto c = on_floor(Shape::capsule(0.05, 0.4), rotated(Vec3::UnitY(), M_PI / 2, Vec3(0, 0, 0.048)));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].depth, 0.002, 1e-12);
  EXPECT_NEAR(c[1].depth, 0.002, 1e-12);
  EXPECT_NEAR(std::abs(c[0].point_W.x() - c[1].point_W.x()), 0.4, 1e-12);
}

TEST(PlaneContacts, CylinderOnItsSideTouchesOnceOnEachRim) {
  const auto c = on_floor(Shape::cylinder(0.07, 0.2), rotated(Vec3::UnitX(), M_PI / 2, Vec3(0, 0, 0.069)));
  ASSERT_EQ(c.size(), 2u);
  for (const auto& p : c) EXPECT_NEAR(p.depth, 0.001, 1e-12);
  EXPECT_NEAR(std::abs(c[0].point_W.y() - c[1].point_W.y()), 0.2, 1e-12);
}

TEST(PlaneContacts, CylinderStandingOnACapIsATripod) {
  const auto c = on_floor(Shape::cylinder(0.07, 0.2), at(Vec3(0.5, 0, 0.099)));
  ASSERT_EQ(c.size(), 3u);
  Vec3 centre = Vec3::Zero();
  for (const auto& p : c) {
    EXPECT_NEAR(p.depth, 0.001, 1e-12);
    EXPECT_NEAR((p.point_W - Vec3(0.5, 0, p.point_W.z())).norm(), 0.07, 1e-12);
    centre += p.point_W / 3.0;
  }
  EXPECT_NEAR(centre.x(), 0.5, 1e-12);
  EXPECT_NEAR(centre.y(), 0.0, 1e-12);
}

TEST(PlaneContacts, TiltedCylinderTouchesWithItsDeepestRimPoint) {
  const Shape cylinder = Shape::cylinder(0.07, 0.2);
  const Pose X = rotated(Vec3(1, 2, 0), 0.4, Vec3(0, 0, 0.1));
  const auto c = on_floor(cylinder, X);
  ASSERT_FALSE(c.empty());
  double deepest = 0;
  for (const auto& p : c) deepest = std::max(deepest, p.depth);
  const Proximity exact = signed_distance(Shape::box(Vec3(10, 10, 1)), at(Vec3(0, 0, -0.5)), cylinder, X);
  EXPECT_NEAR(deepest, -exact.distance, 1e-9);
}

TEST(PlaneContacts, APlaneOfAnyOrientation) {
  // A wall x = 1 facing -x, and a sphere 0.01 m into it.
  const Pose wall{Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), -Vec3::UnitX()).toRotationMatrix(), Vec3(1, 0, 0)};
  std::vector<ContactPoint> c;
  collide(Shape::plane(), wall, Shape::sphere(0.1), at(Vec3(0.91, 5, 5)), c);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].depth, 0.01, 1e-12);
  EXPECT_TRUE(c[0].normal_W.isApprox(-Vec3::UnitX()));
}

TEST(Collide, ConvexPairsGiveTheirDeepestPointMidway) {
  std::vector<ContactPoint> c;
  collide(Shape::sphere(0.1), at(Vec3::Zero()), Shape::sphere(0.1), at(Vec3(0.19, 0, 0)), c);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].depth, 0.01, 1e-15);
  EXPECT_TRUE(c[0].point_W.isApprox(Vec3(0.095, 0, 0)));
  c.clear();
  collide(Shape::sphere(0.1), at(Vec3::Zero()), Shape::sphere(0.1), at(Vec3(0.21, 0, 0)), c);
  EXPECT_TRUE(c.empty());
}

// A sphere and a box go through the closed form whichever comes first: the same point and
// depth, the normal reversed, and what GJK/EPA give (to their tolerance).
TEST(Collide, SphereAndBoxEitherWayRound) {
  const Shape box = Shape::box(Vec3(0.8, 1.2, 0.04)), ball = Shape::sphere(0.07);
  const Pose X_box = at(Vec3(0.65, 0, 0.28));
  for (const double z : {0.369, 0.35, 0.33, 0.30}) {  // apart, shallow, deep, centre in the top
    const Pose X_ball = rotated(Vec3(1, 2, 3), 0.4, Vec3(0.9, 0.3, z));
    std::vector<ContactPoint> box_first, ball_first;
    collide(box, X_box, ball, X_ball, box_first);
    collide(ball, X_ball, box, X_box, ball_first);
    SCOPED_TRACE("z = " + std::to_string(z));
    const Proximity gjk = signed_distance(box, X_box, ball, X_ball);
    ASSERT_EQ(box_first.size(), gjk.distance < 0.0 ? 1u : 0u);
    ASSERT_EQ(ball_first.size(), box_first.size());
    if (box_first.empty()) continue;
    EXPECT_EQ(box_first[0].point_W, ball_first[0].point_W);
    EXPECT_EQ(box_first[0].depth, ball_first[0].depth);
    EXPECT_EQ(box_first[0].normal_W, -ball_first[0].normal_W);
    EXPECT_NEAR(box_first[0].depth, -gjk.distance, 1e-12);
    EXPECT_TRUE(box_first[0].normal_W.isApprox(Vec3::UnitZ(), 1e-12));
    EXPECT_TRUE(box_first[0].point_W.isApprox(0.5 * (gjk.point_A_W + gjk.point_B_W), 1e-12));
  }
}

TEST(Collide, PlaneMustComeFirst) {
  std::vector<ContactPoint> c;
  EXPECT_THROW(collide(Shape::sphere(0.1), Pose::Identity(), Shape::plane(), Pose::Identity(), c), std::invalid_argument);
  EXPECT_THROW(collide(Shape::plane(), Pose::Identity(), Shape::plane(), Pose::Identity(), c), std::invalid_argument);
}

}  // namespace
}  // namespace lwr::contact

namespace lwr::contact {
namespace {

// A capsule, cylinder or box over the middle of a box's face, a few millimetres in or out of
// it, in random orientations: the face acts as a plane, and its deepest point is GJK/EPA's
// signed distance (to their tolerance), along the face's normal; speculative points (margin)
// appear only within the margin. Near an edge the face is not used (GJK/EPA decides).
TEST(BoxFace, AShapeOverAFaceTouchesAsOnAPlaneAndAgreesWithGjkEpa) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Shape table = Shape::box(Vec3(0.8, 1.2, 0.04));  // edge lengths: the face is 0.02 m above its centre
  const Pose X_WT = rotated(Vec3(0.3, -0.2, 1.0), 0.7, Vec3(0.65, 0.0, 0.28));
  const Vec3 up = X_WT.R.col(2);
  const Shape shapes[] = {Shape::capsule(0.05, 0.2), Shape::cylinder(0.07, 0.208), Shape::box(Vec3(0.1, 0.16, 0.06))};
  int touching = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const Shape& b = shapes[trial % 3];
    const Pose R{physics::rotation_about(Vec3(unit(rng), unit(rng), unit(rng)).normalized(), 3.0 * unit(rng)), Vec3::Zero()};
    // Placed over the face's middle, then moved along the normal to a gap in [-4, 4] mm.
    Pose X_WB{R.R, X_WT.transform_point(Vec3(0.2 * unit(rng), 0.3 * unit(rng), 0.02))};
    const double lowest = -half_width(b, X_WB, up);
    const double gap = 0.004 * unit(rng);
    X_WB.p += (gap - lowest) * up;
    std::vector<ContactPoint> points;
    ASSERT_TRUE(box_face_contacts(table, X_WT, b, X_WB, points, 0.005)) << trial;
    const Proximity p = signed_distance(table, X_WT, b, X_WB);
    ASSERT_FALSE(points.empty()) << trial;  // within the margin either way
    double deepest = -1.0;
    for (const ContactPoint& c : points) {
      EXPECT_TRUE(c.normal_W.isApprox(up, 1e-12));
      EXPECT_GT(c.depth, -0.005);
      deepest = std::max(deepest, c.depth);
    }
    EXPECT_NEAR(deepest, -gap, 1e-12) << trial;
    EXPECT_NEAR(deepest, -p.distance, 1e-7) << trial;
    if (deepest > 0.0) {
      ++touching;
      EXPECT_TRUE(p.normal_W.isApprox(up, 1e-5)) << trial;
      // With the margin 0, the touching ones only.
      std::vector<ContactPoint> c;
      ASSERT_TRUE(box_face_contacts(table, X_WT, b, X_WB, c));
      EXPECT_EQ(c.size(), static_cast<std::size_t>(std::count_if(points.begin(), points.end(),
                                                                 [](const ContactPoint& x) { return x.depth > 0.0; })));
    }
  }
  EXPECT_GT(touching, 200);
  // Over the edge of the face: not a face contact.
  Pose X_WB{Mat3::Identity(), X_WT.transform_point(Vec3(0.39, 0.0, 0.02 + 0.05))};
  std::vector<ContactPoint> points;
  EXPECT_FALSE(box_face_contacts(table, X_WT, Shape::cylinder(0.07, 0.104), X_WB, points, 0.005));
  EXPECT_TRUE(points.empty());
}

}  // namespace
}  // namespace lwr::contact
