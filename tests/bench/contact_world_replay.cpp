#include "contact_world_replay.hpp"

#include <time.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>

#include "fmu_test_support.hpp"

namespace lwr::bench {
namespace {

const char* const kParts[4] = {"p", "quat", "w", "v"};
constexpr int kPartSize[4] = {3, 4, 3, 3};

/// Splits one CSV line into its fields (no quotes inside names, numbers unquoted).
void split(const std::string& line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    std::string_view f(line.data() + start, (comma == std::string::npos ? line.size() : comma) - start);
    if (f.size() >= 2 && f.front() == '"' && f.back() == '"') f = f.substr(1, f.size() - 2);
    if (!f.empty() && f.back() == '\r') f.remove_suffix(1);
    fields.push_back(f);
    if (comma == std::string::npos) return;
    start = comma + 1;
  }
}

double number(std::string_view s, const std::string& path, std::size_t line) {
  double x = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (ec != std::errc() || end != s.data() + s.size())
    throw std::runtime_error(path + ":" + std::to_string(line) + ": not a number: '" + std::string(s) + "'");
  return x;
}

}  // namespace

double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double median(std::vector<double> values) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

ContactTrajectory read_contact_trajectory(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty");
  std::vector<std::string_view> fields;
  split(line, fields);
  std::map<std::string, std::size_t, std::less<>> column;
  for (std::size_t i = 0; i < fields.size(); ++i) column.emplace(std::string(fields[i]), i);
  const auto find = [&](const std::string& name) {
    const auto it = column.find(name);
    if (it == column.end()) throw std::runtime_error(path + ": no column \"" + name + "\"");
    return it->second;
  };
  std::vector<std::size_t> input_columns, wrench_columns, q_columns;
  for (int k = 1; k <= kReplayBodies; ++k) {
    const std::string link = "arm.link[" + std::to_string(k) + "].";
    for (int part = 0; part < 4; ++part)
      for (int i = 1; i <= kPartSize[part]; ++i)
        input_columns.push_back(find(link + kParts[part] + "[" + std::to_string(i) + "]"));
    const std::string body = "contact.body[" + std::to_string(k) + "].";
    for (const char* part : {"t", "f"})
      for (int i = 1; i <= 3; ++i) wrench_columns.push_back(find(body + part + "[" + std::to_string(i) + "]"));
    q_columns.push_back(find("arm.q[" + std::to_string(k) + "]"));
  }
  const std::size_t time_column = find("time");
  const std::size_t depth_column = find("contact.max_penetration");
  const std::size_t contacts_column = find("contact.contacts");

  ContactTrajectory t;
  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    split(line, fields);
    if (fields.size() != column.size())
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": " + std::to_string(fields.size()) +
                               " fields, the header has " + std::to_string(column.size()));
    t.time.push_back(number(fields[time_column], path, line_number));
    auto& inputs = t.inputs.emplace_back();
    for (std::size_t i = 0; i < input_columns.size(); ++i) inputs[i] = number(fields[input_columns[i]], path, line_number);
    auto& wrenches = t.wrenches.emplace_back();
    for (std::size_t i = 0; i < wrench_columns.size(); ++i)
      wrenches[i] = number(fields[wrench_columns[i]], path, line_number);
    auto& q = t.q.emplace_back();
    for (std::size_t i = 0; i < q_columns.size(); ++i) q[i] = number(fields[q_columns[i]], path, line_number);
    t.max_penetration.push_back(number(fields[depth_column], path, line_number));
    t.contacts.push_back(static_cast<int>(number(fields[contacts_column], path, line_number)));
  }
  if (t.time.empty()) throw std::runtime_error(path + ": no rows");
  return t;
}

std::size_t row_at(const ContactTrajectory& trajectory, double t) {
  return static_cast<std::size_t>(std::lower_bound(trajectory.time.begin(), trajectory.time.end(), t - 1e-12) -
                                  trajectory.time.begin());
}

ReplayResult replay_contact_world(const std::string& fmu_dir, const ContactTrajectory& trajectory, std::size_t first,
                                  std::size_t last, int repeats, const ReplayContactLaw& law) {
  using fmu::testing::FmuBinary;
  using fmu::testing::FmuInstance;
  last = std::min(last, trajectory.time.size());
  if (first >= last) throw std::runtime_error("replay_contact_world: no rows to replay");
  const FmuBinary binary(fmu_dir + "/binaries/linux64/ContactWorld.so");
  const auto md = fmu::testing::read_model_description(fmu_dir + "/modelDescription.xml");

  std::vector<fmi2ValueReference> input_vrs, wrench_vrs;
  for (int k = 1; k <= kReplayBodies; ++k) {
    const std::string body = "body[" + std::to_string(k) + "].";
    for (int part = 0; part < 4; ++part)
      for (int i = 1; i <= kPartSize[part]; ++i)
        input_vrs.push_back(md.vr(body + kParts[part] + "[" + std::to_string(i) + "]"));
    for (const char* part : {"t", "f"})
      for (int i = 1; i <= 3; ++i) wrench_vrs.push_back(md.vr(body + part + "[" + std::to_string(i) + "]"));
  }
  const fmi2ValueReference depth_vr = md.vr("max_penetration"), contacts_vr = md.vr("contacts");

  ReplayResult result;
  result.calls = last - first;
  std::array<double, kReplayBodies * kWrenchPerBody> wrench{};
  for (int repeat = 0; repeat < repeats; ++repeat) {
    FmuInstance instance(binary, md.guid, fmu::testing::file_uri(fmu_dir + "/resources"), false, "contact");
    if (!instance.component()) throw std::runtime_error("ContactWorld refused to instantiate: " + instance.log_text());
    const std::pair<const char*, double> parameters[] = {
        {"contact_stiffness", law.stiffness},       {"contact_exponent", law.exponent},
        {"contact_damping", law.damping},           {"friction_coefficient", law.friction_coefficient},
        {"friction_velocity", law.friction_velocity}};
    for (const auto& [name, value] : parameters)
      if (instance.set_real(md.vr(name), value) != fmi2OK)
        throw std::runtime_error(std::string("ContactWorld refused ") + name + ": " + instance.log_text());
    if (instance.initialize(trajectory.time[first]) != fmi2OK)
      throw std::runtime_error("ContactWorld did not initialise: " + instance.log_text());
    const fmi2Component c = instance.component();
    const bool check = repeat == 0;
    double contacts = 0.0;
    const double start = thread_seconds();
    for (std::size_t row = first; row < last; ++row) {
      // One communication point as the master makes it: the inputs, the step (nothing to
      // integrate), the wrenches.
      if (binary.fmi2SetReal(c, input_vrs.data(), input_vrs.size(), trajectory.inputs[row].data()) != fmi2OK ||
          binary.fmi2GetReal(c, wrench_vrs.data(), wrench_vrs.size(), wrench.data()) != fmi2OK)
        throw std::runtime_error("ContactWorld refused a call at t = " + std::to_string(trajectory.time[row]) + ": " +
                                 instance.log_text());
      if (check) {
        bool same = true;
        for (std::size_t i = 0; i < wrench.size(); ++i) {
          const double d = std::abs(wrench[i] - trajectory.wrenches[row][i]);
          result.max_wrench_difference = std::max(result.max_wrench_difference, d);
          same = same && wrench[i] == trajectory.wrenches[row][i];
        }
        double depth = 0.0;
        fmi2Integer count = 0;
        binary.fmi2GetReal(c, &depth_vr, 1, &depth);
        binary.fmi2GetInteger(c, &contacts_vr, 1, &count);
        result.max_penetration_difference =
            std::max(result.max_penetration_difference, std::abs(depth - trajectory.max_penetration[row]));
        contacts += count;
        if (!same) ++result.rows_differing;
      }
      const double t = trajectory.time[row];
      const double h = row + 1 < trajectory.time.size() ? trajectory.time[row + 1] - t : 1e-4;
      if (binary.fmi2DoStep(c, t, h, fmi2True) != fmi2OK)
        throw std::runtime_error("ContactWorld refused fmi2DoStep: " + instance.log_text());
    }
    const double seconds = thread_seconds() - start;
    // The first repeat also reads and compares: it is left out of the timing when there are more.
    if (!check || repeats == 1) result.seconds_per_call_repeats.push_back(seconds / result.calls);
    if (check) result.mean_contacts = contacts / result.calls;
  }
  result.seconds_per_call = median(result.seconds_per_call_repeats);
  return result;
}

}  // namespace lwr::bench
