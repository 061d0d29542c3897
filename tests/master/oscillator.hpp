#pragma once
// A mass on a spring, split in two mock slaves coupled through one power bond, for the tests of
// the energy residual and of the adaptive algorithm: the coupled system is the linear
// oscillator m x'' = -k x, whose exact solution is known, and the only error of the
// co-simulation is the coupling's (the force held over each step).
//
//   mass   (slave 0): input F [N] (vr 0); outputs x [m] (vr 1), v [m/s] (vr 2). Its step is
//          exact for the force it holds: x += v h + F h^2 / (2 m), v += F h / m.
//   spring (slave 1): input x [m] (vr 0); output F = -k x [N] (vr 1), computed as soon as x is
//          set (a direct feedthrough, so Gauss-Seidel steps the mass first).
//
// Connections mass.x -> spring.x and spring.F -> mass.F; the bond pairs the effort spring.F with
// the flow mass.v. Over a step of h from (x0, v0) the mass holds F0 = -k x0 and the spring ends
// at F1 = -k x1, so the residual is dE = h/2 (F0 - F1) v1 = h/2 k (x1 - x0) v1 = k v0^2 h^2 / 2
// + O(h^3), and the energy the coupling actually created, (m v1^2 + k x1^2 - m v0^2 - k x0^2)/2,
// is k (x1 - x0)^2 / 2, the same to leading order.
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "master/algorithm.hpp"
#include "master/power_bond.hpp"
#include "mock_slave.hpp"

namespace lwr::master::testing {

class Oscillator {
 public:
  static constexpr fmi2ValueReference mass_F = 0, mass_x = 1, mass_v = 2;
  static constexpr fmi2ValueReference spring_x = 0, spring_F = 1;

  /// m [kg], k [N/m], x0 [m], v0 [m/s]
  Oscillator(double m, double k, double x0, double v0) : m_(m), k_(k), x0_(x0), v0_(v0) {
    mass.reals = {{mass_F, -k * x0}, {mass_x, x0}, {mass_v, v0}};
    spring.reals = {{spring_x, x0}, {spring_F, -k * x0}};
    mass.step = [this](MockSlave& self, double, double h) {
      const double F = self.reals[mass_F];
      attempts.push_back({self.reals, spring.reals});
      self.reals[mass_x] += self.reals[mass_v] * h + F * h * h / (2.0 * m_);
      self.reals[mass_v] += F * h / m_;
      return StepResult::accepted;
    };
    spring.on_input = [this](MockSlave& self) { self.reals[spring_F] = -k_ * self.reals[spring_x]; };
    bond_ids_ = {{"spring", {{{1, ValueType::real, spring_F}, {0, ValueType::real, mass_v}, std::nullopt, 1.0}}}};
    algorithm_ = std::make_unique<Algorithm>(std::vector<Slave*>{&mass, &spring}, connections(),
                                             AlgorithmKind::gauss_seidel, std::vector<std::size_t>{0, 1},
                                             PowerBonds::monitored(bond_ids_));
    bonds_ = std::make_unique<PowerBonds>(*algorithm_, bond_ids_);
  }
  Oscillator(const Oscillator&) = delete;  // the slaves' functions point at this one
  Oscillator& operator=(const Oscillator&) = delete;

  /// Gauss-Seidel, the mass first; it reads mass.v for the bond.
  Algorithm& algorithm() { return *algorithm_; }
  /// The connections and the bond, for an algorithm of another kind or order.
  std::vector<Connection> connections() const {
    return {{{0, ValueType::real, mass_x}, {1, ValueType::real, spring_x}},
            {{1, ValueType::real, spring_F}, {0, ValueType::real, mass_F}}};
  }
  const std::vector<PowerBondIds>& bond_ids() const { return bond_ids_; }
  PowerBonds& bonds() { return *bonds_; }

  double x() { return mass.reals[mass_x]; }
  double v() { return mass.reals[mass_v]; }
  /// m v^2 / 2 + k x^2 / 2 of the slaves' state [J]
  double energy() { return 0.5 * m_ * v() * v() + 0.5 * k_ * x() * x(); }
  double initial_energy() const { return 0.5 * m_ * v0_ * v0_ + 0.5 * k_ * x0_ * x0_; }
  /// x(t) of the exact solution [m]
  double exact_x(double t) const {
    const double w = std::sqrt(k_ / m_);
    return x0_ * std::cos(w * t) + v0_ / w * std::sin(w * t);
  }

  /// Both slaves' variables at the start of each step the mass was asked to take.
  struct Attempt {
    std::map<fmi2ValueReference, double> mass, spring;
  };
  std::vector<Attempt> attempts;

  std::vector<std::string> journal;
  MockSlave mass{"mass", journal};
  MockSlave spring{"spring", journal};

 private:
  double m_, k_, x0_, v0_;
  std::vector<PowerBondIds> bond_ids_;
  std::unique_ptr<Algorithm> algorithm_;
  std::unique_ptr<PowerBonds> bonds_;
};

}  // namespace lwr::master::testing
