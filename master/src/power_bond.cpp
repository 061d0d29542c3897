#include "master/power_bond.hpp"

#include <algorithm>
#include <cmath>

#include "master/error.hpp"

namespace lwr::master {

PowerBonds::PowerBonds(const Algorithm& algorithm, const std::vector<PowerBondIds>& bonds) : algorithm_(algorithm) {
  if (!bonds.empty() && algorithm.kind() == AlgorithmKind::jacobi)
    throw Error("the energy residual of a power bond needs Gauss-Seidel: Jacobi steps every slave on the values of "
                "the start of the step, so the effort read at its end was computed from the flow of its start");
  const std::vector<std::size_t>& order = algorithm.order();
  auto position = [&](std::size_t slave) {
    return static_cast<std::size_t>(std::find(order.begin(), order.end(), slave) - order.begin());
  };
  for (const PowerBondIds& b : bonds)
    for (const BondPortIds& p : b.ports)
      if (position(p.effort.slave) < position(p.flow.slave))
        throw Error("power bond \"" + b.name + "\": the effort's instance \"" +
                    algorithm.slaves()[p.effort.slave]->instance_name() + "\" steps before the flow's instance \"" +
                    algorithm.slaves()[p.flow.slave]->instance_name() +
                    "\" (a direct feedthrough orders them so), so the effort read at the end of a step was computed "
                    "from the flow of its start; the energy residual needs the flow's side to step first");
  for (const PowerBondIds& b : bonds) {
    names_.push_back(b.name);
    std::vector<Port> ports;
    for (const BondPortIds& p : b.ports) {
      Port port{algorithm.handle(p.effort), algorithm.handle(p.flow), p.applied_effort.has_value(), {}, p.power_factor};
      if (p.applied_effort) port.applied = algorithm.handle(*p.applied_effort);
      ports.push_back(port);
    }
    bonds_.push_back(std::move(ports));
  }
  residual_.energy.assign(bonds_.size(), 0.0);
  residual_.level.assign(bonds_.size(), 0.0);
}

std::vector<VariableId> PowerBonds::monitored(const std::vector<PowerBondIds>& bonds) {
  std::vector<VariableId> ids;
  for (const PowerBondIds& b : bonds)
    for (const BondPortIds& p : b.ports) {
      ids.push_back(p.effort);
      ids.push_back(p.flow);
      if (p.applied_effort) ids.push_back(*p.applied_effort);
    }
  return ids;
}

void PowerBonds::before_step() {
  for (auto& ports : bonds_)
    for (Port& p : ports) p.held = algorithm_.value(p.effort);
}

const StepResidual& PowerBonds::after_step(double h) {
  residual_.total = 0.0;
  for (std::size_t b = 0; b < bonds_.size(); ++b) {
    double mismatch_power = 0.0, power = 0.0;
    for (const Port& p : bonds_[b]) {
      const double applied = p.has_applied ? algorithm_.value(p.applied) : p.held;
      const double flow = algorithm_.value(p.flow);
      mismatch_power += (applied - algorithm_.value(p.effort)) * flow * p.factor;
      power += std::abs(applied * flow * p.factor);
    }
    residual_.energy[b] = 0.5 * h * mismatch_power;
    residual_.level[b] = h * power;
    residual_.total += residual_.energy[b];
  }
  return residual_;
}

}  // namespace lwr::master
