// The serialized-state reader of the FMU (the glue's header and the model's own bytes) on any
// bytes: fmi2DeSerializeFMUstate, then fmi2SetFMUstate on a running instance, then reads and
// steps. A blob is either refused with a message, leaving the instance as it was, or it
// becomes a state from which the instance reads back finite values and steps on.
//
// The seeds are states of the FMU itself, serialized at every phase of its life (instantiated,
// initialising, stepping with inputs, after a discarded step, terminated) and, for an FMU
// with an Enumeration parameter (the arm's solver), with each of its first values.
#include <optional>
#include <string>
#include <vector>

#include "fmu_harness.hpp"

namespace lwr::fuzz {
namespace {

/// An instance initialised at t = 0 and stepped `steps` times by 1 ms with its Real inputs at
/// `input` (and its first Enumeration parameter at `enumeration`); `ok` says whether it got
/// that far (the seeds skip a variant the FMU refuses).
struct Running {
  Running(int steps, double input, std::optional<int> enumeration = std::nullopt) {
    callbacks = callbacks_for(log);
    c = instantiate(log, callbacks);
    require(c != nullptr, "a correct fmi2Instantiate failed: " + log.last());
    const FmuUnderTest& fmu = fmu_under_test();
    if (enumeration && !fmu.enumeration_parameters.empty()) {
      const int value = *enumeration;
      log.begin();
      fmi2SetInteger(c, &fmu.enumeration_parameters.front(), 1, &value);
    }
    log.begin();
    ok = fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK && fmi2EnterInitializationMode(c) == fmi2OK &&
         fmi2ExitInitializationMode(c) == fmi2OK;
    std::vector<fmi2Real> inputs(fmu.real_inputs.size(), input);
    for (int i = 0; ok && i < steps; ++i) {
      fmi2SetReal(c, fmu.real_inputs.data(), inputs.size(), inputs.data());
      ok = fmi2DoStep(c, i * 1e-3, 1e-3, fmi2True) == fmi2OK;
    }
  }
  ~Running() {
    if (c != nullptr) fmi2FreeInstance(c);
  }
  Bytes serialize() {
    fmi2FMUstate state = nullptr;
    std::size_t size = 0;
    if (fmi2GetFMUstate(c, &state) != fmi2OK || fmi2SerializedFMUstateSize(c, state, &size) != fmi2OK) return {};
    Bytes bytes(size);
    if (fmi2SerializeFMUstate(c, state, reinterpret_cast<fmi2Byte*>(bytes.data()), size) != fmi2OK) bytes.clear();
    fmi2FreeFMUstate(c, &state);
    return bytes;
  }
  CallLog log;
  fmi2CallbackFunctions callbacks{};
  fmi2Component c = nullptr;
  bool ok = false;
};

}  // namespace

std::vector<Bytes> generated_seeds() {
  std::vector<Bytes> seeds;
  auto add = [&seeds](Bytes b) {
    if (!b.empty()) seeds.push_back(std::move(b));
  };
  {
    CallLog log;
    const fmi2CallbackFunctions callbacks = callbacks_for(log);
    fmi2Component c = instantiate(log, callbacks);
    require(c != nullptr, "a correct fmi2Instantiate failed");
    fmi2FMUstate state = nullptr;
    std::size_t size = 0;
    if (fmi2GetFMUstate(c, &state) == fmi2OK && fmi2SerializedFMUstateSize(c, state, &size) == fmi2OK) {
      Bytes bytes(size);
      if (fmi2SerializeFMUstate(c, state, reinterpret_cast<fmi2Byte*>(bytes.data()), size) == fmi2OK) add(bytes);
    }
    fmi2FreeInstance(c);
  }
  add(Running(0, 0.0).serialize());
  add(Running(20, 0.0).serialize());
  add(Running(20, 5.0).serialize());
  for (int value = 0; value < 6; ++value) add(Running(5, 1.0, value).serialize());
  {
    Running r(3, 0.0);
    r.log.begin();
    if (fmi2DoStep(r.c, 3e-3, 1e300, fmi2True) == fmi2Discard) add(r.serialize());
    fmi2Terminate(r.c);
    add(r.serialize());
  }
  return seeds;
}

}  // namespace lwr::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lwr::fuzz;
  Running r(3, 1.0);
  require(r.ok, "the instance to restore into did not start: " + r.log.last());
  const FmuUnderTest& fmu = fmu_under_test();
  fmi2FMUstate state = nullptr;
  r.log.begin();
  if (checked(fmi2DeSerializeFMUstate(r.c, reinterpret_cast<const fmi2Byte*>(data), size, &state), r.log,
              "fmi2DeSerializeFMUstate") != fmi2OK) {
    // Refused: the instance goes on as before.
    require_finite_reals(r.c, r.log, "a refused fmi2DeSerializeFMUstate");
    return 0;
  }
  r.log.begin();
  const fmi2Status set = checked(fmi2SetFMUstate(r.c, state), r.log, "fmi2SetFMUstate");
  if (set == fmi2Error || set == fmi2Fatal) {
    r.log.begin();
    checked(fmi2FreeFMUstate(r.c, &state), r.log, "fmi2FreeFMUstate");
    return 0;
  }
  // Whatever phase the state holds, reading and stepping are either refused with a message
  // or give finite values.
  fmi2Real t = 0.0;
  r.log.begin();
  checked(fmi2GetRealStatus(r.c, fmi2LastSuccessfulTime, &t), r.log, "fmi2GetRealStatus");
  require_finite_reals(r.c, r.log, "fmi2SetFMUstate");
  std::vector<fmi2Real> inputs(fmu.real_inputs.size(), 2.0);
  for (int i = 0; i < 3; ++i) {
    r.log.begin();
    checked(fmi2SetReal(r.c, fmu.real_inputs.data(), inputs.size(), inputs.data()), r.log, "fmi2SetReal");
    r.log.begin();
    if (checked(fmi2DoStep(r.c, t + i * 1e-3, 1e-3, fmi2True), r.log, "fmi2DoStep") != fmi2OK) break;
    require_finite_reals(r.c, r.log, "fmi2DoStep from a restored state");
  }
  r.log.begin();
  checked(fmi2FreeFMUstate(r.c, &state), r.log, "fmi2FreeFMUstate");
  return 0;
}
