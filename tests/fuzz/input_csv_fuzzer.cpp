// The master's input-CSV reader and its interpolation, on any text. The reader refuses with a
// master Error naming the file and the line, or returns a table of finite numbers in
// non-decreasing time with one value per column and row; interpolating it anywhere gives a
// finite value between the smallest and the largest sample of that column.
#include <algorithm>
#include <cmath>
#include <string>

#include "fuzz_support.hpp"
#include "master/error.hpp"
#include "master/input.hpp"

namespace lwr::fuzz {
std::vector<Bytes> generated_seeds() { return {}; }  // the seeds are resources/scenarios/*.csv
}  // namespace lwr::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lwr::master;
  using lwr::fuzz::require;
  const std::string text(reinterpret_cast<const char*>(data), size);
  InputTable table;
  try {
    table = parse_input_csv(text, "fuzzed.csv");
  } catch (const Error& e) {
    require(std::string(e.what()).rfind("fuzzed.csv", 0) == 0,
            "a refusal does not start with the file's name");
    return 0;
  }
  require(!table.times.empty(), "a table without rows was accepted");
  require(table.columns.size() == table.names.size(), "columns and names differ in number");
  for (std::size_t i = 0; i < table.times.size(); ++i) {
    require(std::isfinite(table.times[i]), "a non-finite time was accepted");
    if (i > 0) require(table.times[i] >= table.times[i - 1], "the time goes backwards");
  }
  // Probe at every sample, between samples and outside the range.
  std::vector<double> probes = table.times;
  for (std::size_t i = 0; i + 1 < table.times.size(); ++i) {
    probes.push_back(0.5 * table.times[i] + 0.5 * table.times[i + 1]);
  }
  probes.push_back(table.times.front() - 1.0);
  probes.push_back(table.times.back() + 1.0);
  for (const auto& column : table.columns) {
    require(column.size() == table.times.size(), "a column has not one value per row");
    const auto [lo, hi] = std::minmax_element(column.begin(), column.end());
    for (double v : column) require(std::isfinite(v), "a non-finite value was accepted");
    for (double t : probes) {
      for (bool discrete : {false, true}) {
        const double v = interpolate_input(table.times, column, t, discrete);
        require(std::isfinite(v), "the interpolation is not finite");
        require(v >= *lo && v <= *hi, "the interpolation leaves the range of the samples");
      }
    }
  }
  return 0;
}
