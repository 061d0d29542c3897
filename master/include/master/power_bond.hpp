#pragma once
// Power bonds: the energy residual of a communication step, the coupling error the adaptive
// algorithm controls (Sadjina et al., "Energy conservation and power bonds in co-simulations",
// Engineering with Computers 33, 2017).
//
// A port of a bond pairs an effort e (an output of side B, say the contact wrench, fed to side
// A) with a flow f (an output of A, the link's twist, fed to B). Exactly coupled, the power
// A takes in, e_A . f, is the power B gives out, e_B . f, at every instant. Over a step A acts
// with the effort it applied, e_A: the held input value, or, when the bond names A's applied
// effort, what A reports it applied at the end of the step (the arm integrating contact slots
// along the step); B's effort at the end of the step is its output e_B(t1). At the step's start
// the two agree (A starts from B's value), so by the trapezoidal rule the energy A took in
// minus the energy B gave out over the step h is
//
//   dE = h/2 sum_ports (e_A(t1) - e_B(t1)) . f(t1)            [J]
//
// positive when the coupling created energy. For a held effort it is h/2 (e_B(t0) - e_B(t1)) f:
// second order in h, as the local coupling error of a zero-order hold is.
//
// This needs e_B(t1) to be B's effort for the flow at t1: Gauss-Seidel with A (the flow's side)
// stepping before B, as it does when B's effort depends directly on the flow (the ContactWorld).
// Stepped the other way round, or with Jacobi, the effort read at the end of a step was computed
// from the flow of its start, and the formula would measure the step before (a third of the
// energy Jacobi creates in the Newton's cradle); the constructor refuses those orders.
#include <string>
#include <vector>

#include "master/algorithm.hpp"

namespace lwr::master {

struct BondPortIds {
  VariableId effort;
  VariableId flow;
  std::optional<VariableId> applied_effort;
  double power_factor = 1.0;  ///< effort * flow * this is in W
};

struct PowerBondIds {
  std::string name;
  std::vector<BondPortIds> ports;
};

/// The energy residual of one step, per bond and in all.
struct StepResidual {
  std::vector<double> energy;  ///< dE per bond [J]
  std::vector<double> level;   ///< h * sum |e_A . f| per bond: the energy through it [J]
  double total = 0.0;          ///< sum of dE [J]
};

class PowerBonds {
 public:
  /// Throws Error when the algorithm is Jacobi or steps a bond's effort side before its flow side.
  PowerBonds(const Algorithm& algorithm, const std::vector<PowerBondIds>& bonds);

  /// Every output the bonds read after a step (for Algorithm's `monitored`).
  static std::vector<VariableId> monitored(const std::vector<PowerBondIds>& bonds);

  std::size_t size() const { return bonds_.size(); }
  const std::string& name(std::size_t bond) const { return names_[bond]; }

  /// Before a step: the efforts the effort side holds out (what the other side is given).
  void before_step();
  /// After a step of h [s]: the residual from the values the algorithm read.
  const StepResidual& after_step(double h);

 private:
  struct Port {
    ValueHandle effort, flow;
    bool has_applied;
    ValueHandle applied;
    double factor;
    double held = 0.0;
  };
  const Algorithm& algorithm_;
  std::vector<std::string> names_;
  std::vector<std::vector<Port>> bonds_;
  StepResidual residual_;
};

}  // namespace lwr::master
