#pragma once
// Input signals from a CSV file, as FMPy reads them: a header row whose first column is the
// time and whose other columns name variables, then rows of numbers (true/false allowed) in
// non-decreasing time. A time that appears twice marks a discontinuity.
//
// The value at time t follows FMPy's Input.interpolate with after_event=True, which is what its
// co-simulation loop applies before each step:
// - before the first row and after the last, the first and last values are held;
// - continuous signals are interpolated linearly; at a repeated time, the value after the
//   discontinuity (the last row with that time) is taken;
// - discrete signals hold the value of the last row whose time is at or before t.
// Times are compared as Python's math.isclose does (relative tolerance 1e-9).
#include <filesystem>
#include <string>
#include <vector>

namespace lwr::master {

struct InputTable {
  std::vector<std::string> names;            ///< the columns after the time, as written
  std::vector<double> times;                 ///< [s], non-decreasing
  std::vector<std::vector<double>> columns;  ///< columns[j][i]: signal j at times[i]
};

/// Parses CSV text; `origin` names it in errors. Throws Error on any malformed content.
InputTable parse_input_csv(const std::string& text, const std::string& origin);
InputTable read_input_csv(const std::filesystem::path& file);

/// The value of the signal `values` (sampled at `times`) at `time`, as described above.
double interpolate_input(const std::vector<double>& times, const std::vector<double>& values,
                         double time, bool discrete);

/// Splits one CSV line into fields, undoing "quoting" ("" inside quotes is one quote).
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace lwr::master
