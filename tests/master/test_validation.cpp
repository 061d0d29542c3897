// The checks that FMPy's validate makes, one broken variant of a valid description each.
#include "master/validation.hpp"

#include <gtest/gtest.h>

#include "model_description_text.hpp"

namespace lwr::master {
namespace {

using testing::replaced;
using testing::valid_model_description;

std::vector<std::string> problems_of(const std::string& xml) {
  return validate(parse_model_description(xml, "test"));
}

void expect_problem(const std::string& xml, const std::string& fragment) {
  const auto problems = problems_of(xml);
  std::string all;
  for (const auto& p : problems) all += p + "\n";
  bool found = false;
  for (const auto& p : problems) found = found || p.find(fragment) != std::string::npos;
  EXPECT_TRUE(found) << "expected a problem with \"" << fragment << "\"; got:\n" << all;
}

TEST(Validation, FindsNoProblemInAValidDescription) {
  EXPECT_EQ(problems_of(valid_model_description()), std::vector<std::string>{});
}

TEST(Validation, FindsDuplicateNames) {
  expect_problem(replaced(valid_model_description(), "name=\"v\"", "name=\"x\""),
                 "has the same name");
}

TEST(Validation, FindsIllegalCombinations) {
  const std::string t = valid_model_description();
  expect_problem(replaced(t, "causality=\"parameter\" variability=\"fixed\"",
                          "causality=\"parameter\" variability=\"continuous\""),
                 "illegal combination");
  expect_problem(replaced(t, "causality=\"input\"", "causality=\"input\" initial=\"approx\""),
                 "illegal combination");
  expect_problem(replaced(t, "variability=\"discrete\"><Integer/>", "><Integer/>"),
                 "must not have variability=\"continuous\"");
}

TEST(Validation, FindsMissingAndForbiddenStartValues) {
  const std::string t = valid_model_description();
  expect_problem(replaced(t, "<Real start=\"0\" unit=\"N\"/>", "<Real unit=\"N\"/>"), "no start value");
  expect_problem(replaced(t, "causality=\"output\"><Real/>", "causality=\"output\"><Real start=\"1\"/>"),
                 "initial=\"calculated\" but a start value");
  expect_problem(replaced(t, "causality=\"independent\"><Real/>",
                          "causality=\"independent\"><Real start=\"0\"/>"),
                 "independent but has a start value");
}

TEST(Validation, FindsUndefinedUnitsAndTypes) {
  const std::string t = valid_model_description();
  expect_problem(replaced(t, "<Real start=\"100\" unit=\"N\"/>", "<Real start=\"100\" unit=\"kN\"/>"),
                 "unit \"kN\"");
  expect_problem(replaced(t, "displayUnit=\"mm\"", "displayUnit=\"km\""), "display unit \"km\"");
  expect_problem(replaced(t, "declaredType=\"Position\"", "declaredType=\"Angle\""),
                 "declared type \"Angle\"");
  expect_problem(replaced(t, "<SimpleType name=\"Position\"><Real unit=\"m\"/>",
                          "<SimpleType name=\"Position\"><Integer/>"),
                 "but its declared type");
}

TEST(Validation, FindsModelStructureOutputsThatDoNotMatch) {
  const std::string t = valid_model_description();
  expect_problem(replaced(t, "<Unknown index=\"5\" dependencies=\"\"/>", ""),
                 "missing from ModelStructure/Outputs");
  expect_problem(replaced(t, "<Unknown index=\"5\" dependencies=\"\"/>",
                          "<Unknown index=\"3\" dependencies=\"\"/>"),
                 "which is not an output");
  expect_problem(replaced(t, "<Unknown index=\"7\" dependencies=\"3\"/>",
                          "<Unknown index=\"70\" dependencies=\"3\"/>"),
                 "index 70 does not refer");
  expect_problem(replaced(t, "dependencies=\"3\"", "dependencies=\"30\""), "dependency 30");
  expect_problem(replaced(t, "dependencies=\"3 4\"", "dependencies=\"3 4\" dependenciesKind=\"fixed\""),
                 "differ in length");
}

TEST(Validation, FindsDerivativesAndInitialUnknownsThatDoNotMatch) {
  const std::string t = valid_model_description();
  expect_problem(replaced(t, "<Real derivative=\"5\"/>", "<Real/>"), "no derivative attribute");
  expect_problem(replaced(t, "<Unknown index=\"5\"/>\n", ""), "InitialUnknowns should list");
}

}  // namespace
}  // namespace lwr::master
