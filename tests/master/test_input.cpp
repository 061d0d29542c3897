// Input CSV parsing and FMPy's interpolation semantics (after_event=True).
#include "master/input.hpp"

#include <gtest/gtest.h>

#include "master/error.hpp"

namespace lwr::master {
namespace {

TEST(InputCsv, ParsesQuotedNamesNumbersAndBooleans) {
  const auto table = parse_input_csv("\"time\",\"arm.tau[1]\",on\r\n0,1.5,false\n1,-2e-3,true\n", "t");
  EXPECT_EQ(table.names, (std::vector<std::string>{"arm.tau[1]", "on"}));
  EXPECT_EQ(table.times, (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(table.columns[0], (std::vector<double>{1.5, -2e-3}));
  EXPECT_EQ(table.columns[1], (std::vector<double>{0.0, 1.0}));
}

TEST(InputCsv, RefusesMalformedFiles) {
  EXPECT_THROW(parse_input_csv("", "t"), Error);
  EXPECT_THROW(parse_input_csv("t,x\n0,1\n", "t"), Error);          // first column not time
  EXPECT_THROW(parse_input_csv("time,x\n", "t"), Error);            // no rows
  EXPECT_THROW(parse_input_csv("time,x\n0,abc\n", "t"), Error);     // not a number
  EXPECT_THROW(parse_input_csv("time,x\n0,1,2\n", "t"), Error);     // too many fields
  EXPECT_THROW(parse_input_csv("time,x\n1,1\n0,2\n", "t"), Error);  // time goes backwards
  EXPECT_THROW(parse_input_csv("time,x,x\n0,1,2\n", "t"), Error);   // duplicate column
  EXPECT_THROW(parse_input_csv("time,x\n0,nan\n", "t"), Error);     // not finite
  EXPECT_THROW(parse_input_csv("time,\"x\n0,1\n", "t"), Error);     // open quote
}

TEST(InputInterpolation, HoldsTheEndValuesOutsideTheTable) {
  const std::vector<double> t = {1.0, 2.0};
  const std::vector<double> v = {10.0, 20.0};
  EXPECT_EQ(interpolate_input(t, v, 0.0, false), 10.0);
  EXPECT_EQ(interpolate_input(t, v, 3.0, false), 20.0);
  EXPECT_EQ(interpolate_input(t, v, 0.0, true), 10.0);
  EXPECT_EQ(interpolate_input(t, v, 3.0, true), 20.0);
}

TEST(InputInterpolation, InterpolatesContinuousSignalsLinearly) {
  const std::vector<double> t = {0.0, 1.0, 3.0};
  const std::vector<double> v = {0.0, 10.0, 30.0};
  EXPECT_DOUBLE_EQ(interpolate_input(t, v, 0.25, false), 2.5);
  EXPECT_DOUBLE_EQ(interpolate_input(t, v, 2.0, false), 20.0);
  EXPECT_EQ(interpolate_input(t, v, 1.0, false), 10.0);
}

TEST(InputInterpolation, HoldsDiscreteSignalsFromTheLastSampleAtOrBefore) {
  const std::vector<double> t = {0.0, 1.0, 3.0};
  const std::vector<double> v = {0.0, 10.0, 30.0};
  EXPECT_EQ(interpolate_input(t, v, 0.5, true), 0.0);
  EXPECT_EQ(interpolate_input(t, v, 1.0, true), 10.0);  // the sample at t counts
  EXPECT_EQ(interpolate_input(t, v, 2.9, true), 10.0);
}

TEST(InputInterpolation, TakesTheValueAfterADiscontinuity) {
  // A step from 0 to 1 at t = 0.5, written as two rows with the same time (as FMPy's example).
  const std::vector<double> t = {0.0, 0.5, 0.5, 1.0};
  const std::vector<double> v = {0.0, 0.0, 1.0, 1.0};
  EXPECT_EQ(interpolate_input(t, v, 0.5, false), 1.0);
  EXPECT_EQ(interpolate_input(t, v, 0.5, true), 1.0);
  EXPECT_EQ(interpolate_input(t, v, 0.25, false), 0.0);
  EXPECT_EQ(interpolate_input(t, v, 0.75, false), 1.0);
  // A ramp into the jump is still interpolated before it.
  const std::vector<double> ramp = {0.0, 1.0, 5.0, 5.0};
  EXPECT_DOUBLE_EQ(interpolate_input(t, ramp, 0.25, false), 0.5);
  EXPECT_EQ(interpolate_input(t, ramp, 0.5, false), 5.0);
}

TEST(InputInterpolation, UsesTheOnlySampleOfAOneRowTable) {
  EXPECT_EQ(interpolate_input({2.0}, {7.0}, 0.0, false), 7.0);
  EXPECT_EQ(interpolate_input({2.0}, {7.0}, 9.0, true), 7.0);
}

}  // namespace
}  // namespace lwr::master
