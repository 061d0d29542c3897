#include "master/input.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "master/error.hpp"
#include "master/model_description.hpp"

namespace lwr::master {
namespace {

bool is_close(double a, double b) {
  return a == b || std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
}

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const auto end = text.find_last_not_of(" \t\r");
  return text.substr(begin, end - begin + 1);
}

}  // namespace

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  bool was_quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field.push_back('"');
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field.push_back(c);
      }
    } else if (c == '"') {
      quoted = true;
      was_quoted = true;
    } else if (c == ',') {
      fields.push_back(was_quoted ? field : trim(field));
      field.clear();
      was_quoted = false;
    } else {
      field.push_back(c);
    }
  }
  if (quoted) throw Error("an unterminated quote");
  fields.push_back(was_quoted ? field : trim(field));
  return fields;
}

InputTable parse_input_csv(const std::string& text, const std::string& origin) {
  std::istringstream lines(text);
  std::string line;
  std::size_t line_number = 0;
  InputTable table;
  bool have_header = false;
  while (std::getline(lines, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    const std::string at = origin + ", line " + std::to_string(line_number) + ": ";
    std::vector<std::string> fields;
    try {
      fields = split_csv_line(line);
    } catch (const Error& e) {
      throw Error(at + e.what());
    }
    if (!have_header) {
      if (fields.empty() || fields.front() != "time") {
        throw Error(at + "the first column must be \"time\"");
      }
      table.names.assign(fields.begin() + 1, fields.end());
      for (std::size_t j = 0; j < table.names.size(); ++j) {
        if (table.names[j].empty()) throw Error(at + "column " + std::to_string(j + 2) + " has no name");
        for (std::size_t k = 0; k < j; ++k) {
          if (table.names[k] == table.names[j]) {
            throw Error(at + "the column \"" + table.names[j] + "\" appears twice");
          }
        }
      }
      table.columns.resize(table.names.size());
      have_header = true;
      continue;
    }
    if (fields.size() != table.names.size() + 1) {
      throw Error(at + "has " + std::to_string(fields.size()) + " fields, the header " +
                  std::to_string(table.names.size() + 1));
    }
    auto number = [&](const std::string& field, std::size_t column) {
      if (auto b = parse_boolean(field); b && (field == "true" || field == "false")) {
        return *b ? 1.0 : 0.0;
      }
      auto value = parse_double(field);
      if (!value || !std::isfinite(*value)) {
        throw Error(at + "column " + std::to_string(column + 1) + ": \"" + field +
                    "\" is not a finite number");
      }
      return *value;
    };
    const double time = number(fields[0], 0);
    if (!table.times.empty() && time < table.times.back()) {
      throw Error(at + "the time goes backwards");
    }
    table.times.push_back(time);
    for (std::size_t j = 0; j < table.names.size(); ++j) {
      table.columns[j].push_back(number(fields[j + 1], j + 1));
    }
  }
  if (!have_header) throw Error(origin + ": the input file is empty");
  if (table.times.empty()) throw Error(origin + ": the input file has no rows");
  return table;
}

InputTable read_input_csv(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read the input file '" + file.string() + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_input_csv(text.str(), "'" + file.string() + "'");
}

double interpolate_input(const std::vector<double>& t, const std::vector<double>& v, double time,
                         bool discrete) {
  const std::size_t n = t.size();
  if (n == 0) throw Error("an input signal has no samples");
  if (n < 2) return v[0];
  // i0: the first sample at or after `time` (numpy.searchsorted, side left)
  std::size_t i0 = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), time) - t.begin());
  if (i0 == 0) return v[0];
  if (i0 == n) return v[n - 1];
  if (discrete) {
    std::size_t i = i0 - 1;
    while (i + 1 < n && (t[i + 1] < time || is_close(time, t[i + 1]))) ++i;
    return v[i];
  }
  if (is_close(time, t[i0]) && i0 < n - 1 && is_close(t[i0], t[i0 + 1])) {
    while (i0 < n - 1 && is_close(t[i0], t[i0 + 1])) ++i0;
    return v[i0];
  }
  const double t0 = t[i0 - 1];
  const double t1 = t[i0];
  const double w0 = (t1 - time) / (t1 - t0);
  return w0 * v[i0 - 1] + (1.0 - w0) * v[i0];
}

}  // namespace lwr::master
