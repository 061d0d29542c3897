// The joint angles' sin_cos against the C library: within a few ulps everywhere a joint can be,
// the library itself beyond.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "lwr/physics/sincos.hpp"

namespace lwr::physics {
namespace {

double ulps(double a, double b) {
  const double scale = std::max(std::abs(b), 1e-300);
  return std::abs(a - b) / (std::numeric_limits<double>::epsilon() * scale);
}

TEST(SinCos, AgreesWithTheLibraryToAFewUlpsOnJointAngles) {
  double worst_abs = 0.0;
  for (double x = -20.0; x <= 20.0; x += 1.0 / 4096) {
    double s, c;
    sin_cos(x, s, c);
    // Absolute error against the library, relative to 1 (values pass through zero).
    worst_abs = std::max({worst_abs, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
  }
  EXPECT_LT(worst_abs, 4 * std::numeric_limits<double>::epsilon());
}

TEST(SinCos, AbsoluteAccuracyAtRandomAnglesAndRelativeNearZero) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> angle(-1e4, 1e4);
  const double eps = std::numeric_limits<double>::epsilon();
  for (int i = 0; i < 100000; ++i) {
    const double x = angle(rng);
    double s, c;
    sin_cos(x, s, c);
    EXPECT_LE(std::abs(s - std::sin(x)), 2 * eps) << x;
    EXPECT_LE(std::abs(c - std::cos(x)), 2 * eps) << x;
  }
  for (int n = 0; n < 60; ++n) {  // tiny angles: sin x ~ x to the last bits
    const double x = std::ldexp(0.7, -n);
    double s, c;
    sin_cos(x, s, c);
    EXPECT_LE(ulps(s, std::sin(x)), 2.0) << x;
    EXPECT_LE(ulps(c, std::cos(x)), 2.0) << x;
  }
}

TEST(SinCos, LargeAndNonFiniteAnglesGoToTheLibrary) {
  double s, c;
  sin_cos(1e7, s, c);
  EXPECT_EQ(s, std::sin(1e7));
  EXPECT_EQ(c, std::cos(1e7));
  sin_cos(std::numeric_limits<double>::quiet_NaN(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
  sin_cos(std::numeric_limits<double>::infinity(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
  sin_cos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
}

}  // namespace
}  // namespace lwr::physics
