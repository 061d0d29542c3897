// Helpers shared by the integrator tests.
#ifndef LWR_TESTS_INTEGRATOR_TEST_HELPERS_H
#define LWR_TESTS_INTEGRATOR_TEST_HELPERS_H

#include <gtest/gtest.h>

#include <string>

#include "lwr/integrator/integrator.h"

namespace lwr::integrator::testing {

/// Settings for `method` with rtol = atol = tolerance and the given fixed step [s].
inline Settings settings_for(Method method, double tolerance = 1e-8, double fixed_step = 1e-4) {
  Settings settings;
  settings.method = method;
  settings.relative_tolerance = tolerance;
  settings.absolute_tolerance = tolerance;
  settings.fixed_step = fixed_step;
  return settings;
}

/// For INSTANTIATE_TEST_SUITE_P: the method's name as the test's suffix.
inline std::string method_test_name(const ::testing::TestParamInfo<Method>& info) {
  return std::string(method_name(info.param));
}

}  // namespace lwr::integrator::testing

#endif  // LWR_TESTS_INTEGRATOR_TEST_HELPERS_H
