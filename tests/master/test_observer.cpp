// The result CSV: header, quoting, %.17g round trip, Booleans as 0/1, one flushed row per call.
#include "master/observer.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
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

TEST(CsvFormat, NumbersRoundTripThroughSeventeenDigits) {
  for (double x : {0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23, 0.0, 1e16 + 2}) {
    const std::string text = format_csv_number(x);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), x) << text;
  }
  EXPECT_EQ(format_csv_number(0.1), "0.10000000000000001");
  EXPECT_EQ(format_csv_number(2.0), "2");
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
  EXPECT_EQ(read_file(file), "\"time\",\"arm.q\",\"arm.mode\",\"arm.on\"\n0,0.10000000000000001,-7,1\n");
  arm.reals[3] = 2.0;
  arm.booleans[5] = 0;
  observer.record(0.5);
  EXPECT_EQ(read_file(file),
            "\"time\",\"arm.q\",\"arm.mode\",\"arm.on\"\n0,0.10000000000000001,-7,1\n0.5,2,-7,0\n");
  EXPECT_EQ(observer.rows(), 2u);
}

TEST(CsvObserver, RefusesAFileItCannotCreate) {
  EXPECT_THROW(CsvObserver("/nonexistent-dir/x.csv", {}), Error);
}

}  // namespace
}  // namespace lwr::master
