#include "lwr/integrator/method.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace lwr::integrator {
namespace {

// The integer values are an FMU parameter's: a renumbering would silently change the method
// of every saved simulation setup.
TEST(Method, IntegerValuesAreStable) {
  EXPECT_EQ(static_cast<int>(Method::cvode_bdf), 0);
  EXPECT_EQ(static_cast<int>(Method::cvode_adams), 1);
  EXPECT_EQ(static_cast<int>(Method::arkode_erk), 2);
  EXPECT_EQ(static_cast<int>(Method::arkode_dirk), 3);
  EXPECT_EQ(static_cast<int>(Method::rk4), 4);
  EXPECT_EQ(static_cast<int>(Method::euler), 5);
  EXPECT_EQ(static_cast<int>(Method::ros34pw2), 6);
  EXPECT_EQ(static_cast<int>(Method::ck45_ros34pw2), 7);
}

TEST(Method, NamesAndIntegersRoundTrip) {
  std::set<std::string> names;
  for (Method method : kAllMethods) {
    const std::string name(method_name(method));
    EXPECT_TRUE(names.insert(name).second) << "duplicate name " << name;
    EXPECT_EQ(method_from_name(name), method);
    EXPECT_EQ(method_from_int(static_cast<int>(method)), method);
  }
  EXPECT_EQ(names.size(), 8u);
}

TEST(Method, UnknownNamesAndIntegersAreRefused) {
  EXPECT_FALSE(method_from_name("CVODE_BDF").has_value());
  EXPECT_FALSE(method_from_name("").has_value());
  EXPECT_FALSE(method_from_int(-1).has_value());
  EXPECT_FALSE(method_from_int(8).has_value());
}

TEST(Method, OnlyTheFixedStepMethodsAreNotAdaptive) {
  EXPECT_TRUE(is_adaptive(Method::cvode_bdf));
  EXPECT_TRUE(is_adaptive(Method::cvode_adams));
  EXPECT_TRUE(is_adaptive(Method::arkode_erk));
  EXPECT_TRUE(is_adaptive(Method::arkode_dirk));
  EXPECT_FALSE(is_adaptive(Method::rk4));
  EXPECT_FALSE(is_adaptive(Method::euler));
  EXPECT_TRUE(is_adaptive(Method::ros34pw2));
  EXPECT_TRUE(is_adaptive(Method::ck45_ros34pw2));
}

}  // namespace
}  // namespace lwr::integrator
