// The MassSpringDamper FMU: the variable table, the state struct and do_step around the
// exact discretization of mass_spring_damper.hpp. The first and smallest user of the glue.
#include <cmath>
#include <cstdint>
#include <memory>

#include "lwr/fmu/model.hpp"
#include "lwr/fmu/model_description.hpp"
#include "mass_spring_damper.hpp"

namespace lwr::msd {
namespace {

using fmu::StepResult;

/// Every value the FMU state holds; only doubles, so its bytes have no padding.
struct Values {
  double F = 0.0;   ///< input force on the mass, along x [N]
  double x = 0.0;   ///< position [m]
  double v = 0.0;   ///< velocity [m/s]
  double I = 1.0;   ///< mass [kg]
  double C = 1.0;   ///< compliance [m/N]
  double R = 1.0;   ///< damping [N s/m]
  double x0 = 0.0;  ///< start position [m]
  double v0 = 0.0;  ///< start velocity [m/s]
};

class MassSpringDamperModel final : public fmu::Model {
 public:
  void declare_variables(fmu::VariableTable& t) override {
    t.real("F", 1, &values_.F).input().unit("N").start(0.0)
        .description("force applied to the mass, along x (held over a step)");
    t.real("x", 2, &values_.x).output().unit("m").depends_on({}).initially_depends_on({"x0"})
        .description("position of the mass along x, 0 where the spring is relaxed");
    t.real("v", 3, &values_.v).output().unit("m/s").depends_on({})
        .initially_depends_on({"v0"}).description("velocity of the mass along x");
    t.real("I", 4, &values_.I).parameter().tunable().unit("kg").min(0.0).start(1.0)
        .description("mass (bond-graph inertia), > 0");
    t.real("C", 5, &values_.C).parameter().tunable().unit("m/N").min(0.0).start(1.0)
        .description("spring compliance (1 / stiffness); 0 removes the spring");
    t.real("R", 6, &values_.R).parameter().tunable().unit("N.s/m").min(0.0).start(1.0)
        .description("viscous damping (bond-graph resistance)");
    t.real("x0", 7, &values_.x0).parameter().unit("m").start(0.0)
        .description("position at the start time");
    t.real("v0", 8, &values_.v0).parameter().unit("m/s").start(0.0)
        .description("velocity at the start time");
  }

  std::optional<std::string> check_parameters() const override {
    if (!(values_.I > 0.0)) {
      return "mass I = " + fmu::format_real(values_.I) + " kg must be > 0";
    }
    return std::nullopt;  // C >= 0 and R >= 0 are their min attributes
  }

  std::optional<std::string> exit_initialization() override {
    values_.x = values_.x0;
    values_.v = values_.v0;
    started_ = true;
    return std::nullopt;
  }

  void compute_outputs() override {
    if (!started_) {  // Initialization Mode: the outputs are the start state
      values_.x = values_.x0;
      values_.v = values_.v0;
    }
  }

  StepResult do_step(double /*t*/, double h) override {
    step_.prepare(Parameters{values_.I, values_.C, values_.R}, h);
    const State next = step_.step(State{values_.x, values_.v}, values_.F);
    values_.x = next.x;
    values_.v = next.v;
    return StepResult::ok();
  }

  void reset() override {
    values_ = Values{};
    started_ = false;
  }

  void save_state(fmu::StateWriter& out) const override {
    out.write(values_);
    out.write(static_cast<std::uint8_t>(started_));
  }

  void restore_state(fmu::StateReader& in) override {
    const auto values = in.read<Values>();
    const auto started = in.read<std::uint8_t>();
    values_ = values;
    started_ = started != 0;
  }

 private:
  Values values_;
  bool started_ = false;  ///< past fmi2ExitInitializationMode: x, v are the state
  ExactStep step_;        ///< derived from the values, so not part of the FMU state
};

fmu::ModelInfo model_info() {
  fmu::ModelInfo info;
  info.model_name = "MassSpringDamper";
  info.model_identifier = "MassSpringDamper";
  info.description =
      "A mass on a spring and a damper in one dimension: I dv/dt = F - R v - x/C, dx/dt = v. "
      "Integrated exactly (matrix exponential, force held over a step).";
  info.author = "lwr-cosim";
  info.version = "1.0.0";
  info.default_experiment.start_time = 0.0;
  info.default_experiment.stop_time = 10.0;
  info.default_experiment.step_size = 0.001;
  return info;
}

}  // namespace
}  // namespace lwr::msd

const lwr::fmu::FmuDefinition& lwr::fmu::fmu_definition() {
  static const FmuDefinition definition{
      lwr::msd::model_info(), [](const InstanceContext&) -> std::unique_ptr<Model> {
        return std::make_unique<lwr::msd::MassSpringDamperModel>();
      }};
  return definition;
}
