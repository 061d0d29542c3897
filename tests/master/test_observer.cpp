// The result CSV: header, quoting, shortest exact round trip, Booleans as 0/1, one flushed row per call.
#include "master/observer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <thread>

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

TEST(CsvObserver, WritesTimeFirstAndTheRowsKeptAtFlush) {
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
  const std::string header = "\"time\",\"arm.q\",\"arm.mode\",\"arm.on\"\n";
  EXPECT_EQ(read_file(file), header);  // the header at once
  observer.record(0.0);
  arm.reals[3] = 2.0;
  arm.booleans[5] = 0;
  observer.record(0.5);
  // The file holds whole rows only, the ones rows() counts, up to last_time().
  const std::string in_file = read_file(file);
  ASSERT_EQ(in_file.substr(0, header.size()), header);
  EXPECT_EQ(static_cast<std::size_t>(std::count(in_file.begin(), in_file.end(), '\n')), observer.rows() + 1);
  observer.flush();
  EXPECT_EQ(read_file(file), header + "0,0.1,-7,1\n0.5,2,-7,0\n");
  EXPECT_EQ(observer.rows(), 2u);
  EXPECT_EQ(observer.last_time(), 0.5);
}

TEST(CsvObserver, WritesRowsAfterATenthOfASecondOr64KBWithoutFlush) {
  TemporaryDirectory dir;
  std::vector<std::string> journal;
  MockSlave arm("arm", journal);
  arm.reals[3] = 0.1;
  const auto file = dir.path() / "out.csv";
  CsvObserver observer(file, {{&arm, ValueType::real, 3, "arm.q"}});
  // A row recorded more than 0.1 s after the last write goes out with it.
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  observer.record(0.0);
  EXPECT_EQ(read_file(file), "\"time\",\"arm.q\"\n0,0.1\n");
  EXPECT_EQ(observer.rows(), 1u);
  // Rows in quick succession go out once 64 KB wait: 10,000 rows of 1e-05,0.1 are 110 KB.
  for (int i = 1; i <= 10000; ++i) observer.record(1e-5 * i);
  EXPECT_GT(observer.rows(), 1u);
  EXPECT_GE(read_file(file).size(), std::size_t{1} << 16);
  observer.flush();
  EXPECT_EQ(observer.rows(), 10001u);
  EXPECT_EQ(observer.last_time(), 1e-5 * 10000);
}

TEST(CsvObserver, TheDestructorWritesWhatWaits) {
  TemporaryDirectory dir;
  std::vector<std::string> journal;
  MockSlave arm("arm", journal);
  arm.reals[3] = 0.25;
  const auto file = dir.path() / "out.csv";
  {
    CsvObserver observer(file, {{&arm, ValueType::real, 3, "arm.q"}});
    observer.record(1.0);
  }
  EXPECT_EQ(read_file(file), "\"time\",\"arm.q\"\n1,0.25\n");
}

TEST(CsvObserver, RefusesAFileItCannotCreate) {
  EXPECT_THROW(CsvObserver("/nonexistent-dir/x.csv", {}), Error);
}

}  // namespace
}  // namespace lwr::master
