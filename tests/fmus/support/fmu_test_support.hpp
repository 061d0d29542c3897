// Helpers for testing FMU binaries the way an importer uses them: dlopen the .so, resolve
// the fmi2* functions with dlsym, instantiate with a logger that records every message,
// and read modelDescription.xml. Shared by the tests of every FMU (link lwr_fmu_test_support).
//
//   const FmuBinary fmu(LWR_FMU_BINARY_MassSpringDamper);
//   const ModelDescription md = read_model_description(LWR_FMU_MODEL_DESCRIPTION_...);
//   FmuInstance instance(fmu, md.guid);
//   instance.initialize();                       // setup experiment, enter, exit
//   instance.set_real(md.vr("F"), 1.0);
//   EXPECT_EQ(instance.do_step(0.0, 0.001), fmi2OK);
//   EXPECT_TRUE(instance.logged("illegal call sequence"));
#pragma once

#include <cstddef>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fmi2/fmi2.h"

namespace lwr::fmu::testing {

struct CommandResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};

/// Runs `command` with /bin/sh and collects what it prints.
CommandResult run_command(const std::string& command);

std::string read_text_file(const std::string& path);

/// "file:///abs/path" with characters outside RFC 3986's unreserved set percent-encoded.
std::string file_uri(const std::string& absolute_path);

/// The fmi2* functions of one FMU binary. Throws std::runtime_error (with dlerror's text)
/// when the binary cannot be loaded or lacks a function.
class FmuBinary {
 public:
  explicit FmuBinary(const std::string& path);
  ~FmuBinary();
  FmuBinary(const FmuBinary&) = delete;
  FmuBinary& operator=(const FmuBinary&) = delete;

  fmi2GetTypesPlatformTYPE* fmi2GetTypesPlatform;
  fmi2GetVersionTYPE* fmi2GetVersion;
  fmi2SetDebugLoggingTYPE* fmi2SetDebugLogging;
  fmi2InstantiateTYPE* fmi2Instantiate;
  fmi2FreeInstanceTYPE* fmi2FreeInstance;
  fmi2SetupExperimentTYPE* fmi2SetupExperiment;
  fmi2EnterInitializationModeTYPE* fmi2EnterInitializationMode;
  fmi2ExitInitializationModeTYPE* fmi2ExitInitializationMode;
  fmi2TerminateTYPE* fmi2Terminate;
  fmi2ResetTYPE* fmi2Reset;
  fmi2GetRealTYPE* fmi2GetReal;
  fmi2GetIntegerTYPE* fmi2GetInteger;
  fmi2GetBooleanTYPE* fmi2GetBoolean;
  fmi2GetStringTYPE* fmi2GetString;
  fmi2SetRealTYPE* fmi2SetReal;
  fmi2SetIntegerTYPE* fmi2SetInteger;
  fmi2SetBooleanTYPE* fmi2SetBoolean;
  fmi2SetStringTYPE* fmi2SetString;
  fmi2GetFMUstateTYPE* fmi2GetFMUstate;
  fmi2SetFMUstateTYPE* fmi2SetFMUstate;
  fmi2FreeFMUstateTYPE* fmi2FreeFMUstate;
  fmi2SerializedFMUstateSizeTYPE* fmi2SerializedFMUstateSize;
  fmi2SerializeFMUstateTYPE* fmi2SerializeFMUstate;
  fmi2DeSerializeFMUstateTYPE* fmi2DeSerializeFMUstate;
  fmi2GetDirectionalDerivativeTYPE* fmi2GetDirectionalDerivative;
  fmi2SetRealInputDerivativesTYPE* fmi2SetRealInputDerivatives;
  fmi2GetRealOutputDerivativesTYPE* fmi2GetRealOutputDerivatives;
  fmi2DoStepTYPE* fmi2DoStep;
  fmi2CancelStepTYPE* fmi2CancelStep;
  fmi2GetStatusTYPE* fmi2GetStatus;
  fmi2GetRealStatusTYPE* fmi2GetRealStatus;
  fmi2GetIntegerStatusTYPE* fmi2GetIntegerStatus;
  fmi2GetBooleanStatusTYPE* fmi2GetBooleanStatus;
  fmi2GetStringStatusTYPE* fmi2GetStringStatus;

  /// The names of every function above, in the standard's order.
  static const std::vector<std::string>& function_names();

 private:
  void* handle_ = nullptr;
};

struct LogMessage {
  std::string instance_name;
  fmi2Status status = fmi2OK;
  std::string category;
  std::string text;  ///< after printf formatting, as an importer shows it
};

/// One FMU instance with a logger that records every message; freed on destruction.
/// component() is null when fmi2Instantiate refused (messages() then says why).
class FmuInstance {
 public:
  FmuInstance(const FmuBinary& fmu, const std::string& guid,
              const std::string& resource_uri = "", bool logging_on = false,
              const std::string& name = "instance", fmi2Type type = fmi2CoSimulation);
  ~FmuInstance();
  FmuInstance(const FmuInstance&) = delete;
  FmuInstance& operator=(const FmuInstance&) = delete;

  fmi2Component component() const { return component_; }
  const FmuBinary& fmu() const { return fmu_; }

  // The usual calls, on this instance.
  fmi2Status setup_experiment(double start_time = 0.0,
                              std::optional<double> stop_time = std::nullopt);
  fmi2Status enter_initialization_mode();
  fmi2Status exit_initialization_mode();
  /// setup_experiment(start_time), enter and exit Initialization Mode; fmi2OK if all were.
  fmi2Status initialize(double start_time = 0.0);
  fmi2Status do_step(double t, double h);

  fmi2Status set_real(fmi2ValueReference vr, double value);
  fmi2Status set_integer(fmi2ValueReference vr, int value);
  fmi2Status set_boolean(fmi2ValueReference vr, bool value);
  fmi2Status set_string(fmi2ValueReference vr, const char* value);
  /// The value, or NaN / INT_MIN / nothing when fmi2Get* did not return fmi2OK.
  double real(fmi2ValueReference vr) const;
  int integer(fmi2ValueReference vr) const;
  std::optional<bool> boolean(fmi2ValueReference vr) const;
  std::optional<std::string> string(fmi2ValueReference vr) const;

  std::vector<LogMessage> messages() const;
  /// Whether a recorded message contains `fragment`.
  bool logged(std::string_view fragment) const;
  /// Whether a recorded message of `category` contains `fragment`.
  bool logged(std::string_view category, std::string_view fragment) const;
  void clear_messages();
  /// Every message, one per line (for assertion failure output).
  std::string log_text() const;

 private:
  static void record(fmi2ComponentEnvironment environment, fmi2String instance_name,
                     fmi2Status status, fmi2String category, fmi2String message, ...);

  const FmuBinary& fmu_;
  fmi2CallbackFunctions callbacks_{};
  mutable std::mutex mutex_;
  std::vector<LogMessage> messages_;
  fmi2Component component_ = nullptr;
};

/// The parts of modelDescription.xml the tests check.
struct ModelDescription {
  struct Variable {
    std::string name;
    fmi2ValueReference vr = 0;
    std::string type;  ///< Real, Integer, Boolean, String, Enumeration
    std::string causality = "local";
    std::string variability = "continuous";
    std::string initial;  ///< as written; empty when absent
    std::optional<std::string> start;
  };
  struct Unknown {
    std::size_t index = 0;  ///< 1-based position in ModelVariables
    std::optional<std::vector<std::size_t>> dependencies;
  };

  std::string model_name;
  std::string guid;
  std::string model_identifier;  ///< of the CoSimulation element
  bool has_model_exchange = false;
  std::optional<double> default_stop_time;
  std::optional<double> default_step_size;
  std::vector<std::string> log_categories;
  std::vector<Variable> variables;
  std::vector<Unknown> outputs;
  std::vector<Unknown> initial_unknowns;

  /// The value reference of the variable called `name`; throws std::out_of_range if none.
  fmi2ValueReference vr(const std::string& name) const;
  const Variable& variable(const std::string& name) const;
};

/// Parses the file; throws std::runtime_error when it is not a readable FMI 2.0 description.
ModelDescription read_model_description(const std::string& path);

}  // namespace lwr::fmu::testing
