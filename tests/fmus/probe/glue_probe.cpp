// GlueProbe: a test-only FMU that exercises what MassSpringDamper does not: every variable
// type (Integer, Boolean, String, Enumeration), every causality, a direct feedthrough, a
// tunable parameter the model checks, a model log category, and steps that end on request
// in a Discard, an Error, an exception or std::bad_alloc. It also links SUNDIALS statically
// (for its `norm2` output), which shows that add_fmu() takes lwr_sundials_static and still
// exports only fmi2*.
//
//   x' = u (unless frozen),  y = gain * u + x,  norm2 = u^2 + x^2 (by N_VDotProd)
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cstdint>
#include <memory>
#include <new>
#include <stdexcept>

#include "lwr/fmu/model.hpp"
#include "lwr/fmu/model_description.hpp"

namespace {

using lwr::fmu::StepResult;

enum class Mode : std::int32_t {
  normal = 1,
  discard_at_event = 2,  ///< the step that passes event_time stops there: fmi2Discard
  fail_at_event = 3,     ///< ... returns StepResult::error: fmi2Error
  throw_at_event = 4,    ///< ... throws std::runtime_error: fmi2Error
  exhaust_at_event = 5,  ///< ... throws std::bad_alloc: fmi2Fatal
};

/// The FMU state's numbers; doubles and 32-bit integers only (no padding).
struct Values {
  double u = 0.0;
  double y = 0.0;
  double gain = 1.0;
  double event_time = 1.0;
  double x = 0.0;
  double time = 0.0;
  double norm2 = 0.0;
  std::int32_t counter = 0;
  std::int32_t mode = static_cast<std::int32_t>(Mode::normal);
  std::int32_t frozen = 0;
  std::int32_t warn = 0;
};

class GlueProbe final : public lwr::fmu::Model {
 public:
  explicit GlueProbe(const lwr::fmu::InstanceContext& context)
      : logger_(context.logger), resources_(context.resources_dir.value_or("")) {
    if (SUNContext_Create(nullptr, &sundials_) != 0) throw std::runtime_error("no SUNContext");
    vector_ = N_VNew_Serial(2, sundials_);
    if (vector_ == nullptr) throw std::bad_alloc();
  }
  ~GlueProbe() override {
    N_VDestroy(vector_);
    SUNContext_Free(&sundials_);
  }
  GlueProbe(const GlueProbe&) = delete;
  GlueProbe& operator=(const GlueProbe&) = delete;

  void declare_variables(lwr::fmu::VariableTable& t) override {
    t.real("time", 0, [this] { return values_.time; }).causality(lwr::fmu::Causality::independent)
        .description("the model's time").unit("s");
    t.real("u", 1, &values_.u).input().start(0.0).min(-100.0).max(100.0).unit("m/s")
        .description("rate of x");
    t.real("y", 2, &values_.y).output().depends_on({"u"}).unit("m")
        .description("gain * u + x (direct feedthrough of u)");
    t.real("gain", 3, &values_.gain).parameter().tunable().start(1.0).unit("s")
        .description("feedthrough gain, not 0 (checked by the model)");
    t.enumeration("mode", 4, "ProbeMode", &values_.mode).parameter().start(1)
        .description("what the step passing event_time does");
    t.real("event_time", 5, &values_.event_time).parameter().start(1.0).unit("s");
    t.real("x", 6, &values_.x).local().exact().start(0.0).unit("m")
        .description("integral of u");
    t.integer("counter", 7, &values_.counter).output().depends_on({})
        .description("steps taken");
    t.boolean("frozen", 8, [this] { return values_.frozen != 0; },
              [this](bool b) { values_.frozen = b ? 1 : 0; })
        .input().start(false).description("holds x when true");
    t.boolean("warn", 9, [this] { return values_.warn != 0; },
              [this](bool b) { values_.warn = b ? 1 : 0; })
        .parameter().tunable().start(false).description("log a warning at every step");
    t.string("label", 10, &label_).parameter().start("probe")
        .description("must not be empty (checked at fmi2ExitInitializationMode)");
    t.string("resources", 11, [this] { return resources_; }).calculated_parameter()
        .description("the resources folder the glue handed to the model");
    t.integer("answer", 12, &answer_).output().constant().start(42).depends_on({});
    t.real("norm2", 13, &values_.norm2).output().depends_on({"u"}).unit("m2/s2")
        .description("u^2 + x^2, computed with SUNDIALS N_VDotProd");
    t.real_array("w", 20, w_, 3).local().approx().start(0.5).description("an array");
  }

  std::optional<std::string> check_parameters() const override {
    if (values_.gain == 0.0) return std::string("gain must not be 0");
    return std::nullopt;
  }

  std::optional<std::string> exit_initialization() override {
    if (label_.empty()) return std::string("label must not be empty");
    return std::nullopt;
  }

  void setup_experiment(const lwr::fmu::Experiment& experiment) override {
    values_.time = experiment.start_time;
  }

  void compute_outputs() override {
    values_.y = values_.gain * values_.u + values_.x;
    NV_Ith_S(vector_, 0) = values_.u;
    NV_Ith_S(vector_, 1) = values_.x;
    values_.norm2 = N_VDotProd(vector_, vector_);
  }

  StepResult do_step(double t, double h) override {
    const auto mode = static_cast<Mode>(values_.mode);
    if (mode != Mode::normal && t + h > values_.event_time) {
      switch (mode) {
        case Mode::discard_at_event: {
          advance(values_.event_time - t);
          values_.time = values_.event_time;
          return StepResult::discard("event_time reached", values_.event_time);
        }
        case Mode::fail_at_event: return StepResult::error("failing at event_time as asked");
        case Mode::throw_at_event: throw std::runtime_error("throwing at event_time as asked");
        case Mode::exhaust_at_event: throw std::bad_alloc();
        case Mode::normal: break;
      }
    }
    advance(h);
    values_.time = t + h;
    ++values_.counter;
    if (values_.warn != 0) logger_.warning("warning at t = " + lwr::fmu::format_real(t) + " as asked");
    if (logger_.enabled("logProbe")) {
      logger_.info("logProbe", "step to t = " + lwr::fmu::format_real(values_.time) + " (100% done)");
    }
    return StepResult::ok();
  }

  void reset() override {
    values_ = Values{};
    label_.clear();
  }

  void save_state(lwr::fmu::StateWriter& out) const override {
    out.write(values_);
    out.write_reals(w_, 3);
    out.write_string(label_);
  }

  void restore_state(lwr::fmu::StateReader& in) override {
    values_ = in.read<Values>();
    in.read_reals(w_, 3);
    label_ = in.read_string();
  }

 private:
  void advance(double dt) {
    if (values_.frozen == 0) values_.x += values_.u * dt;
  }

  lwr::fmu::Logger& logger_;
  std::string resources_;
  SUNContext sundials_ = nullptr;
  N_Vector vector_ = nullptr;
  Values values_;
  double w_[3] = {0.0, 0.0, 0.0};
  std::string label_;
  std::int32_t answer_ = 42;
};

lwr::fmu::ModelInfo probe_info() {
  lwr::fmu::ModelInfo info;
  info.model_name = "GlueProbe";
  info.model_identifier = "GlueProbe";
  info.description = "Test-only FMU exercising the generic FMI 2.0 glue";
  info.version = "1";
  lwr::fmu::Unit m2s2;
  m2s2.name = "m2/s2";
  m2s2.base.m = 2;
  m2s2.base.s = -2;
  info.units.push_back(m2s2);
  info.enumeration_types.push_back(
      {"ProbeMode",
       "what the step passing event_time does",
       "",
       {{"normal", 1, "steps normally"},
        {"discard_at_event", 2, "stops at event_time: fmi2Discard"},
        {"fail_at_event", 3, "fmi2Error"},
        {"throw_at_event", 4, "throws std::runtime_error: fmi2Error"},
        {"exhaust_at_event", 5, "throws std::bad_alloc: fmi2Fatal"}}});
  info.log_categories.push_back({"logProbe", "one message per step"});
  info.default_experiment.stop_time = 2.0;
  info.default_experiment.step_size = 0.1;
  return info;
}

}  // namespace

const lwr::fmu::FmuDefinition& lwr::fmu::fmu_definition() {
  static const FmuDefinition definition{
      probe_info(), [](const InstanceContext& context) -> std::unique_ptr<Model> {
        return std::make_unique<GlueProbe>(context);
      }};
  return definition;
}
