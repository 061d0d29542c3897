// The result CSV: header, quoting, shortest exact round trip, Booleans as 0/1, one flushed row per call.
#include "master/observer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "master/error.hpp"
#include "master/temporary_directory.hpp"
#include "mock_slave.hpp"

namespace lwr::master {
namespace {

using testing::MockSlave;

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(CsvFormat, NumbersRoundTripExactlyInTheirShortestForm) {
  for (double x : {0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23, 0.0, 1e16 + 2, 4.9e-324, -1.7976931348623157e308,
                   std::nextafter(1.0, 2.0), -2.2250738585072014e-308}) {
    const std::string text = format_csv_number(x);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), x) << text;
  }
  // Random bit patterns, every finite one of them.
  std::mt19937_64 bits(5);
  for (int i = 0; i < 100000; ++i) {
    const std::uint64_t pattern = bits();
    double x;
    std::memcpy(&x, &pattern, sizeof x);
    if (!std::isfinite(x)) continue;
    const std::string text = format_csv_number(x);
    ASSERT_EQ(std::strtod(text.c_str(), nullptr), x) << text;
  }
  EXPECT_EQ(format_csv_number(0.1), "0.1");
  EXPECT_EQ(format_csv_number(2.0), "2");
  EXPECT_EQ(format_csv_number(-0.0), "-0");
  EXPECT_EQ(format_csv_number(1e-7), "1e-07");
  EXPECT_EQ(format_csv_number(std::numeric_limits<double>::infinity()), "inf");
}

TEST(CsvFormat, NamesAreQuotedWithQuotesDoubled) {
  EXPECT_EQ(quote_csv("arm.q[1]"), "\"arm.q[1]\"");
  EXPECT_EQ(quote_csv("a \"b\", c"), "\"a \"\"b\"\", c\"");
}

TEST(CsvObserver, WritesTimeFirstAndARowPerRecordFlushedAtOnce) {
  TemporaryDirectory dir;
  std::vector<std::string> journal;
  MockSlave arm("arm", journal);
  arm.reals[3] = 0.1;
  arm.integers[4] = -7;
  arm.booleans[5] = 42;  // any non-zero fmi2Boolean is true
  const auto file = dir.path() / "out.csv";
  CsvObserver observer(file, {{&arm, ValueType::real, 3, "arm.q"},
                              {&arm, ValueType::integer, 4, "arm.mode"},
                              {&arm, ValueType::boolean, 5, "arm.on"}});
  observer.record(0.0);
  // Flushed: the row is on disk while the observer is still open.
  EXPECT_EQ(read_file(file), "\"time\",\"arm.q\",\"arm.mode\",\"arm.on\"\n0,0.1,-7,1\n");
  arm.reals[3] = 2.0;
  arm.booleans[5] = 0;
  observer.record(0.5);
  EXPECT_EQ(read_file(file),
            "\"time\",\"arm.q\",\"arm.mode\",\"arm.on\"\n0,0.1,-7,1\n0.5,2,-7,0\n");
  EXPECT_EQ(observer.rows(), 2u);
}

TEST(CsvObserver, RefusesAFileItCannotCreate) {
  EXPECT_THROW(CsvObserver("/nonexistent-dir/x.csv", {}), Error);
}

}  // namespace
}  // namespace lwr::master
