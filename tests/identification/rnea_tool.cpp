// lwr-rnea: lwr::physics::rnea() on the command line, so that the Python identification's
// inverse dynamics and regressor (identification/lwr_identification) can be checked against the
// model the FMU uses.
//
//   lwr-rnea URDF < samples.csv > tau.csv
//
// Input: one sample per line, 3 dof comma-separated numbers q [rad], qd [rad/s], qdd [rad/s^2];
// lines starting with '#' and empty lines are skipped. Output: one line of dof torques [N m]
// per sample (%.17g). Gravity is the chain's default, (0, 0, -9.81) m/s^2. Exit status 1 with
// a message naming the line on bad input, 2 on a bad command line.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "lwr/physics/chain.hpp"
#include "lwr/physics/dynamics.hpp"
#include "lwr/physics/robot_description.hpp"

namespace {

/// The comma-separated numbers of one line; false with a reason when one is not a finite number.
bool parse_line(const std::string& line, std::vector<double>& values, std::string& why) {
  values.clear();
  std::stringstream fields(line);
  std::string field;
  while (std::getline(fields, field, ',')) {
    const char* begin = field.c_str();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(begin, &end);
    while (end && (*end == ' ' || *end == '\t' || *end == '\r')) ++end;
    if (end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
      why = "'" + field + "' is not a finite number";
      return false;
    }
    values.push_back(v);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: lwr-rnea URDF < q,qd,qdd CSV > tau CSV\n";
    return 2;
  }
  try {
    const lwr::physics::SerialChain chain = lwr::physics::SerialChain::from_description(lwr::physics::read_urdf(argv[1]));
    lwr::physics::Workspace ws(chain);
    const int n = chain.dof();
    Eigen::VectorXd q(n), qd(n), qdd(n), tau(n);
    std::string line, why;
    std::vector<double> values;
    for (long number = 1; std::getline(std::cin, line); ++number) {
      if (line.empty() || line[0] == '#') continue;
      if (!parse_line(line, values, why)) {
        std::cerr << "lwr-rnea: line " << number << ": " << why << "\n";
        return 1;
      }
      if (static_cast<int>(values.size()) != 3 * n) {
        std::cerr << "lwr-rnea: line " << number << ": " << values.size() << " numbers; the robot has " << n
                  << " joints, so q, qd, qdd need " << 3 * n << "\n";
        return 1;
      }
      for (int j = 0; j < n; ++j) {
        q[j] = values[j];
        qd[j] = values[n + j];
        qdd[j] = values[2 * n + j];
      }
      lwr::physics::rnea(chain, ws, q, qd, qdd, nullptr, tau);
      for (int j = 0; j < n; ++j) std::printf(j + 1 < n ? "%.17g," : "%.17g\n", tau[j]);
    }
  } catch (const std::exception& e) {
    std::cerr << "lwr-rnea: " << e.what() << "\n";
    return 1;
  }
  return std::fflush(stdout) == 0 ? 0 : 1;
}
