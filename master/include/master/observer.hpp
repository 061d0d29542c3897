#pragma once
// The result file: one CSV row per communication point, `time` first, then one column per
// observed variable under its quoted name ("instance.variable" in a system), numbers in the
// shortest form that reads back as the same double, Booleans as 0 and 1. Each row is written as a
// whole or not at all, so a run that fails keeps every row up to the failure, and only those.
// Rows go out together, at 64 KB or a tenth of a second after the last write, whichever comes
// first (a write per row cost 7 % of the default scenario's run); flush() writes what waits.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "master/slave.hpp"

namespace lwr::master {

struct ObservedVariable {
  Slave* slave = nullptr;
  ValueType type = ValueType::real;  ///< real, integer or boolean; strings are not recorded
  fmi2ValueReference reference = 0;
  std::string column;
};

/// Writes the CSV text of one value or name; exposed for the tests.
std::string format_csv_number(double value);
std::string quote_csv(const std::string& text);

class CsvObserver {
 public:
  /// Creates (truncates) `file` and writes the header. Throws Error when it cannot.
  CsvObserver(const std::filesystem::path& file, std::vector<ObservedVariable> variables);
  ~CsvObserver();
  CsvObserver(const CsvObserver&) = delete;
  CsvObserver& operator=(const CsvObserver&) = delete;

  /// Reads every observed variable and writes the row for `time` [s] (or keeps it for the next
  /// write, see above). Throws Error when a write fails; the file then holds the rows before.
  void record(double time);
  /// Writes the rows kept so far. Throws Error as record() does.
  void flush();
  /// The rows in the file, and the time of its last row.
  std::size_t rows() const { return rows_; }
  std::optional<double> last_time() const { return last_time_; }

 private:
  /// Writes `text` at the file's end; returns how much went out (all, unless a write failed:
  /// errno says why).
  std::size_t write(const std::string& text);
  /// After a failed write: cuts the file back to its complete rows and throws Error(`error`).
  [[noreturn]] void fail_write(int error);

  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::vector<ObservedVariable> variables_;
  std::size_t rows_ = 0;
  std::optional<double> last_time_;
  std::size_t complete_bytes_ = 0;  ///< the header and the rows written whole
  // The rows not written yet: their text, where each ends in it, and their times.
  std::string pending_;
  std::vector<std::size_t> pending_ends_;
  std::vector<double> pending_times_;
  std::chrono::steady_clock::time_point last_write_ = std::chrono::steady_clock::now();
  // Variables grouped per slave and type, so that one row costs one call per group.
  struct Group {
    Slave* slave;
    ValueType type;
    std::vector<fmi2ValueReference> references;
    std::vector<std::size_t> columns;
  };
  std::vector<Group> groups_;
  std::vector<double> row_;
  // Reused from row to row: a row allocates nothing once the first is written.
  std::vector<double> reals_;
  std::vector<int> integers_;
  std::string line_;
};

}  // namespace lwr::master
