// Runs a scenario of resources/scenarios/ with the master and reads its result CSV, for the
// scenario tests. The scenarios are the copies in <build>/scenarios/ (target lwr_scenarios),
// where each .ssd finds its FMUs in ../fmus/.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace lwr::scenarios {

/// The columns of a result CSV by name ("time", "arm.q[1]", ...).
class Result {
 public:
  const std::vector<double>& operator[](const std::string& name) const;
  bool has(const std::string& name) const { return columns_.count(name) > 0; }
  std::size_t rows() const { return rows_; }
  /// The row whose time is nearest t.
  std::size_t row_at(double t) const;

  static Result read(const std::string& csv_file);

  /// What lwr-cosim printed (stdout and stderr), with the adaptive algorithm's summary line.
  std::string master_output;

 private:
  std::map<std::string, std::vector<double>> columns_;
  std::size_t rows_ = 0;
};

/// Runs `lwr-cosim run <scenarios>/<name>.ssd [extra arguments]` with the input file
/// <name>.csv, or the one of the scenario it is a variant of (arm_motion1_rk4 -> arm_motion1.csv),
/// into a fresh result file, <name>.csv or, with a tag, <name>_<tag>.csv (two tests of one
/// scenario may run at once). Throws std::runtime_error with the master's output if it fails.
Result run_scenario(const std::string& name, const std::string& extra_arguments = "", const std::string& tag = "");

}  // namespace lwr::scenarios
