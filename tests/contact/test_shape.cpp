#include <gtest/gtest.h>

#include <random>

#include "lwr/contact/shape.hpp"
#include "shape_samples.hpp"

namespace lwr::contact {
namespace {

/// Points of the whole shape's surface, by construction from its dimensions (not from the
/// support function): the support must be at least as far along d as each of them.
std::vector<Vec3> surface_samples(const Shape& s, std::mt19937& rng) {
  std::vector<Vec3> out;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    switch (s.type) {
      case Shape::Type::sphere: out.push_back(s.radius * testing::random_unit(rng)); break;
      case Shape::Type::capsule:
        out.push_back(Vec3(0, 0, u(rng) * s.half_length) + s.radius * testing::random_unit(rng));
        break;
      case Shape::Type::cylinder: {
        const double angle = M_PI * u(rng);
        out.push_back(Vec3(s.radius * std::cos(angle), s.radius * std::sin(angle), u(rng) * s.half_length));
        break;
      }
      case Shape::Type::box: {
        Vec3 x(u(rng), u(rng), u(rng));
        x[i % 3] = u(rng) > 0 ? 1.0 : -1.0;  // on one of the six faces
        out.push_back(x.cwiseProduct(s.half_extents));
        break;
      }
      case Shape::Type::plane: break;
    }
  }
  return out;
}

TEST(Shape, SupportIsTheFarthestPointOfTheShape) {
  std::mt19937 rng(1);
  for (const Shape& s : {Shape::sphere(0.07), Shape::capsule(0.05, 0.3), Shape::cylinder(0.07, 0.2),
                         Shape::box(Vec3(0.1, 0.2, 0.3))}) {
    SCOPED_TRACE(to_string(s.type));
    const auto samples = surface_samples(s, rng);
    for (int i = 0; i < 200; ++i) {
      const Vec3 d = testing::random_unit(rng);
      const double h = testing::support_value(s, Pose::Identity(), d);
      double farthest = -1e9;
      for (const Vec3& x : samples) farthest = std::max(farthest, d.dot(x));
      EXPECT_GE(h, farthest - 1e-12);
      EXPECT_LE(h, farthest + 0.02 * s.bounding_radius());  // and the samples come close to it
    }
  }
}

TEST(Shape, SupportOfABoxIsTheCornerOnTheDirectionsSide) {
  const Shape box = Shape::box(Vec3(2.0, 4.0, 6.0));
  EXPECT_EQ(box.core_support(Vec3(1, -1, 1)), Vec3(1, -2, 3));
  EXPECT_EQ(box.core_support(Vec3(-0.1, 5, -2)), Vec3(-1, 2, -3));
}

TEST(Shape, CoreAndMarginMakeTheSweptShapes) {
  EXPECT_EQ(Shape::sphere(0.3).margin(), 0.3);
  EXPECT_EQ(Shape::sphere(0.3).core_support(Vec3(1, 2, 3)), Vec3::Zero());
  const Shape capsule = Shape::capsule(0.1, 0.4);
  EXPECT_EQ(capsule.margin(), 0.1);
  EXPECT_EQ(capsule.core_support(Vec3(5, 0, -1)), Vec3(0, 0, -0.2));
  EXPECT_EQ(Shape::cylinder(0.1, 0.4).margin(), 0.0);
  EXPECT_EQ(Shape::box(Vec3::Ones()).margin(), 0.0);
}

TEST(Shape, BoundingRadiusHoldsTheShape) {
  std::mt19937 rng(2);
  for (const Shape& s : {Shape::sphere(0.07), Shape::capsule(0.05, 0.3), Shape::cylinder(0.07, 0.2),
                         Shape::box(Vec3(0.1, 0.2, 0.3))}) {
    for (int i = 0; i < 500; ++i) {
      const Vec3 d = testing::random_unit(rng);
      EXPECT_LE(testing::support_value(s, Pose::Identity(), d), s.bounding_radius() + 1e-15);
    }
  }
  EXPECT_TRUE(std::isinf(Shape::plane().bounding_radius()));
}

TEST(Shape, CheckRefusesUnusableDimensions) {
  EXPECT_EQ(Shape::sphere(0.1).check(), "");
  EXPECT_NE(Shape::sphere(0.0).check(), "");
  EXPECT_NE(Shape::sphere(-1.0).check(), "");
  EXPECT_NE(Shape::sphere(std::nan("")).check(), "");
  EXPECT_EQ(Shape::capsule(0.1, 0.0).check(), "");  // a capsule of length 0 is a sphere
  EXPECT_NE(Shape::capsule(0.1, -0.1).check(), "");
  EXPECT_NE(Shape::cylinder(0.1, 0.0).check(), "");
  EXPECT_NE(Shape::box(Vec3(1, 0, 1)).check(), "");
  EXPECT_NE(Shape::box(Vec3(1, 1, INFINITY)).check(), "");
  EXPECT_EQ(Shape::plane().check(), "");
}

}  // namespace
}  // namespace lwr::contact
