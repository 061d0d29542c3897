#include "scenario_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "fmu_test_support.hpp"

namespace lwr::scenarios {

const std::vector<double>& Result::operator[](const std::string& name) const {
  const auto it = columns_.find(name);
  if (it == columns_.end()) throw std::out_of_range("the result has no column \"" + name + "\"");
  return it->second;
}

std::size_t Result::row_at(double t) const {
  const std::vector<double>& time = (*this)["time"];
  const auto it = std::lower_bound(time.begin(), time.end(), t);
  if (it == time.end()) return time.size() - 1;
  const std::size_t i = static_cast<std::size_t>(it - time.begin());
  return i > 0 && std::abs(time[i - 1] - t) < std::abs(time[i] - t) ? i - 1 : i;
}

Result Result::read(const std::string& csv_file) {
  std::ifstream in(csv_file);
  if (!in) throw std::runtime_error("cannot read " + csv_file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) {
    if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') cell = cell.substr(1, cell.size() - 2);
    names.push_back(cell);
  }
  Result r;
  std::vector<std::vector<double>*> columns;
  for (const std::string& name : names) columns.push_back(&r.columns_[name]);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const char* s = line.c_str();
    for (std::size_t c = 0; c < columns.size(); ++c) {
      char* end = nullptr;
      columns[c]->push_back(std::strtod(s, &end));
      if (end == s) throw std::runtime_error(csv_file + ": bad number in row " + std::to_string(r.rows_ + 2));
      s = *end == ',' ? end + 1 : end;
    }
    ++r.rows_;
  }
  return r;
}

Result run_scenario(const std::string& name, const std::string& extra_arguments, const std::string& tag) {
  const std::filesystem::path dir = LWR_SCENARIO_DIR;
  const std::filesystem::path ssd = dir / (name + ".ssd");
  std::filesystem::path input = dir / (name + ".csv");
  if (!std::filesystem::exists(input) && name.find('_') != std::string::npos)
    input = dir / (name.substr(0, name.rfind('_')) + ".csv");
  const std::filesystem::path out_dir = std::filesystem::path(LWR_SCENARIO_OUTPUT_DIR);
  std::filesystem::create_directories(out_dir);
  const std::filesystem::path out = out_dir / (name + (tag.empty() ? "" : "_" + tag) + ".csv");
  std::string command = std::string("'") + LWR_COSIM_EXE + "' run '" + ssd.string() + "' --output-file '" + out.string() + "'";
  if (std::filesystem::exists(input)) command += " --input-file '" + input.string() + "'";
  command += " " + extra_arguments;
  const auto run = lwr::fmu::testing::run_command(command);
  if (run.exit_code != 0) throw std::runtime_error(command + "\nexit code " + std::to_string(run.exit_code) + "\n" + run.output);
  Result result = Result::read(out.string());
  result.master_output = run.output;
  return result;
}

}  // namespace lwr::scenarios
