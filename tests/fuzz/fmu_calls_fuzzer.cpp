// An FMU instance (two, at times) driven through arbitrary sequences of fmi2* calls with
// arbitrary arguments: legal and illegal orders, unknown and mistyped value references, NaN,
// huge and subnormal values, foreign and freed FMU states, damaged serialized states, null
// pointers where the standard allows an importer to pass them wrongly. Every call must pass the
// checks of fmu_harness.hpp; the sanitizers catch the rest.
//
// The input is a program: one byte picks the operation, the bytes after it its arguments
// (ByteReader gives zeros past the end). generated_seeds() writes the programs of ordinary
// sessions: initialise and step, with inputs, FMU states and serialization, and a reset.
#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "enum_arguments.h"
#include "fmu_harness.hpp"

namespace lwr::fuzz {
namespace {

enum Op : std::uint8_t {
  kInstantiate, kFree, kSetup, kEnter, kExit, kDoStep, kSetReal, kGetReal, kSetInteger, kGetInteger,
  kSetBoolean, kGetBoolean, kSetString, kGetString, kGetState, kSetState, kFreeState, kSerialize,
  kDeserialize, kTerminate, kReset, kDebugLogging, kStatus, kUnsupported, kRun, kSetInputs, kOpCount
};

/// At most this many fmi2DoStep calls per input: the work of one call is bounded by the FMU
/// (max_steps), the work of a program by this.
constexpr int kMaxSteps = 200;

const char* fuzzed_string(ByteReader& in, std::string& storage) {
  static const char* const table[] = {
      "", "kuka_lwr4plus.urdf", "scenes/lwr_table.xml", "scenes/cradle.xml", "/nonexistent.urdf",
      "../kuka_lwr4plus.urdf", "scenes", "/", "%s%n#1#", nullptr, "/dev/zero", "/dev/null", "/proc/self/mem"};
  constexpr std::size_t n = sizeof table / sizeof table[0];
  const std::uint8_t b = in.byte();
  if (b < n) return table[b];
  storage = in.text(24);
  return storage.c_str();
}

class Session {
 public:
  Session() {
    for (int k = 0; k < 2; ++k) callbacks_[k] = callbacks_for(log_[k]);
  }
  ~Session() {
    for (int k = 0; k < 2; ++k) free_instance(k);
  }

  void run(ByteReader& in) {
    while (!in.empty()) {
      const int k = in.byte() & 1;  // which instance
      const Op op = static_cast<Op>(in.byte() % kOpCount);
      if (op == kInstantiate) {
        instantiate_variant(k, in);
        continue;
      }
      if (c_[k] == nullptr) continue;
      step(k, op, in);
    }
  }

 private:
  fmi2Status check(int k, fmi2Status status, const char* function) { return checked(status, log_[k], function); }

  void free_instance(int k) {
    if (c_[k] != nullptr) fmi2FreeInstance(c_[k]);
    c_[k] = nullptr;
    states_[k].clear();
  }

  void instantiate_variant(int k, ByteReader& in) {
    free_instance(k);
    const FmuUnderTest& fmu = fmu_under_test();
    const std::uint8_t variant = in.byte();
    if (variant < 160) {
      c_[k] = instantiate(log_[k], callbacks_[k], k == 0 ? "first" : "second");
      require(c_[k] != nullptr, "a correct fmi2Instantiate failed: " + log_[k].last());
      return;
    }
    std::string name = k == 0 ? "first" : "second", guid = fmu.guid, location = fmu.resource_uri;
    std::string storage;
    int type = fmi2CoSimulation;
    const fmi2CallbackFunctions* functions = &callbacks_[k];
    fmi2CallbackFunctions no_logger = callbacks_[k];
    no_logger.logger = nullptr;
    switch (variant % 8) {
      case 0: name = in.text(16); break;
      case 1: guid = in.text(40); break;
      case 2: location = fuzzed_string(in, storage) == nullptr ? "" : storage; break;
      case 3: location = "file://" + in.text(40); break;
      case 4: type = fuzzed_integer(in); break;
      case 5: functions = nullptr; break;
      case 6: functions = &no_logger; break;
      case 7: location = fmu.resource_uri + in.text(12); break;
    }
    log_[k].begin();
    const bool visible = in.flag();
    const bool logging_on = in.flag();
    log_[k].all_categories_on = logging_on;
    c_[k] = lwr_fuzz_instantiate(name.c_str(), type, guid.c_str(), location.c_str(), functions, visible,
                                 logging_on);
    if (functions == nullptr || functions->logger == nullptr) {
      require(c_[k] == nullptr, "fmi2Instantiate accepted callbacks without a logger");
    } else {
      require(c_[k] != nullptr || log_[k].messages() > 0, "fmi2Instantiate refused without a message");
    }
  }

  /// A value reference: mostly one of `own` (the variables of the type at hand), sometimes
  /// a Real (of another type, for the Integer, Boolean and String functions), or any number.
  /// Two bytes, then four more for any number.
  fmi2ValueReference pick(ByteReader& in, const std::vector<fmi2ValueReference>& own) {
    const std::uint8_t b = in.byte();
    const std::uint8_t index = in.byte();
    const FmuUnderTest& fmu = fmu_under_test();
    if (b < 230 && !own.empty()) return own[index % own.size()];
    if (b < 245) return fmu.reals[(index * 7u) % fmu.reals.size()];
    return in.u32();
  }

  /// The FMU's time as it reports it, or the last value seen.
  double current_time(int k) {
    fmi2Real t = time_[k];
    log_[k].begin();
    if (check(k, fmi2GetRealStatus(c_[k], fmi2LastSuccessfulTime, &t), "fmi2GetRealStatus") == fmi2OK) time_[k] = t;
    return time_[k];
  }

  fmi2Status do_step(int k, double t, double h, const char* what) {
    ++steps_;
    log_[k].begin();
    const fmi2Status s = check(k, fmi2DoStep(c_[k], t, h, fmi2True), "fmi2DoStep");
    if (s == fmi2OK) {
      time_[k] = t + h;
      require_finite_reals(c_[k], log_[k], what);
    }
    return s;
  }

  /// One of the instance's states, or null (two bytes, whatever the list holds).
  fmi2FMUstate* pick_state(int k, ByteReader& in) {
    auto& list = states_[k];
    const std::uint8_t which = in.byte();
    const std::uint8_t index = in.byte();
    if (list.empty() || which < 40) return nullptr;
    return &list[index % list.size()];
  }

  void step(int k, Op op, ByteReader& in) {
    const FmuUnderTest& fmu = fmu_under_test();
    fmi2Component c = c_[k];
    CallLog& log = log_[k];
    switch (op) {
      case kInstantiate: break;
      case kFree: free_instance(k); break;
      case kSetup: {
        const bool tol = in.flag();
        const double tolerance = fuzzed_real(in);
        const double start = in.flag() ? 0.0 : fuzzed_real(in);
        const bool stop = in.flag();
        const double stop_time = fuzzed_real(in);
        log.begin();
        if (check(k, fmi2SetupExperiment(c, tol, tolerance, start, stop, stop_time), "fmi2SetupExperiment") == fmi2OK) {
          time_[k] = start;
        }
        break;
      }
      case kEnter:
        log.begin();
        check(k, fmi2EnterInitializationMode(c), "fmi2EnterInitializationMode");
        break;
      case kExit:
        log.begin();
        if (check(k, fmi2ExitInitializationMode(c), "fmi2ExitInitializationMode") == fmi2OK) {
          require_finite_reals(c, log, "fmi2ExitInitializationMode");
        }
        break;
      case kDoStep: {
        if (steps_ >= kMaxSteps) break;
        const std::uint8_t mode = in.byte();
        const double t = mode < 200 ? current_time(k) : fuzzed_real(in);
        const double h = (mode & 1) ? fuzzed_real(in) : 1e-3;
        if (do_step(k, t, h, "fmi2DoStep") == fmi2Discard) current_time(k);
        break;
      }
      case kRun: {
        const int n = 1 + static_cast<int>(in.below(32));
        const double h = (in.byte() & 3) == 0 ? 1e-2 : 1e-3;
        for (int i = 0; i < n && steps_ < kMaxSteps; ++i) {
          if (do_step(k, current_time(k), h, "a run of fmi2DoStep") != fmi2OK) break;
        }
        break;
      }
      case kSetReal:
      case kSetInputs: {
        std::vector<fmi2ValueReference> vr;
        std::vector<fmi2Real> value;
        if (op == kSetInputs) {
          vr = fmu.real_inputs;
          const double scale = fuzzed_real(in);
          for (std::size_t i = 0; i < vr.size(); ++i) value.push_back(scale * ((in.byte() % 17) - 8) / 8.0);
        } else {
          const std::size_t n = 1 + in.below(4);
          for (std::size_t i = 0; i < n; ++i) {
            vr.push_back(pick(in, fmu.reals));
            value.push_back(fuzzed_real(in));
          }
        }
        log.begin();
        check(k, fmi2SetReal(c, vr.data(), vr.size(), value.data()), "fmi2SetReal");
        break;
      }
      case kGetReal: {
        const std::size_t n = in.below(5);
        std::vector<fmi2ValueReference> vr;
        for (std::size_t i = 0; i < n; ++i) vr.push_back(pick(in, fmu.reals));
        std::vector<fmi2Real> value(n + 1);
        log.begin();
        check(k, fmi2GetReal(c, n == 0 && in.flag() ? nullptr : vr.data(), n, value.data()), "fmi2GetReal");
        break;
      }
      case kSetInteger:
      case kSetBoolean: {
        const std::size_t n = 1 + in.below(3);
        std::vector<fmi2ValueReference> vr;
        std::vector<int> value;
        for (std::size_t i = 0; i < n; ++i) {
          vr.push_back(pick(in, op == kSetInteger ? fmu.integers : fmu.booleans));
          value.push_back(fuzzed_integer(in));
        }
        log.begin();
        if (op == kSetInteger) {
          check(k, fmi2SetInteger(c, vr.data(), n, value.data()), "fmi2SetInteger");
        } else {
          check(k, fmi2SetBoolean(c, vr.data(), n, value.data()), "fmi2SetBoolean");
        }
        break;
      }
      case kGetInteger:
      case kGetBoolean: {
        const std::size_t n = 1 + in.below(3);
        std::vector<fmi2ValueReference> vr;
        for (std::size_t i = 0; i < n; ++i) vr.push_back(pick(in, op == kGetInteger ? fmu.integers : fmu.booleans));
        std::vector<int> value(n);
        log.begin();
        if (op == kGetInteger) {
          check(k, fmi2GetInteger(c, vr.data(), n, value.data()), "fmi2GetInteger");
        } else {
          check(k, fmi2GetBoolean(c, vr.data(), n, value.data()), "fmi2GetBoolean");
        }
        break;
      }
      case kSetString: {
        const fmi2ValueReference vr = pick(in, fmu.strings);
        std::string storage;
        const fmi2String value = fuzzed_string(in, storage);
        log.begin();
        check(k, fmi2SetString(c, &vr, 1, &value), "fmi2SetString");
        break;
      }
      case kGetString: {
        const fmi2ValueReference vr[2] = {pick(in, fmu.strings), pick(in, fmu.strings)};
        fmi2String value[2] = {nullptr, nullptr};
        const std::size_t n = 1 + in.below(2);
        log.begin();
        if (check(k, fmi2GetString(c, vr, n, value), "fmi2GetString") == fmi2OK) {
          for (std::size_t i = 0; i < n; ++i) require(value[i] != nullptr, "fmi2GetString gave a NULL string");
        }
        break;
      }
      case kGetState: {
        fmi2FMUstate* target = pick_state(k, in);
        fmi2FMUstate fresh = nullptr;
        log.begin();
        const fmi2Status s = check(k, fmi2GetFMUstate(c, target != nullptr ? target : &fresh), "fmi2GetFMUstate");
        if (s == fmi2OK && target == nullptr) {
          require(fresh != nullptr, "fmi2GetFMUstate returned fmi2OK and no state");
          states_[k].push_back(fresh);
        }
        break;
      }
      case kSetState: {
        const std::uint8_t b = in.byte();
        const std::uint8_t index = in.byte();
        int bogus = 0;
        fmi2FMUstate state = &bogus;  // not a state of anyone: must be refused, never read
        if (b < 200 && !states_[k].empty()) state = states_[k][index % states_[k].size()];
        else if (b < 230 && !states_[1 - k].empty()) state = states_[1 - k].front();  // the other instance's
        else if (b < 240) state = nullptr;
        log.begin();
        if (check(k, fmi2SetFMUstate(c, state), "fmi2SetFMUstate") == fmi2OK) current_time(k);
        break;
      }
      case kFreeState: {
        fmi2FMUstate* target = pick_state(k, in);
        fmi2FMUstate none = nullptr;
        log.begin();
        const fmi2Status s = check(k, fmi2FreeFMUstate(c, target != nullptr ? target : &none), "fmi2FreeFMUstate");
        if (s == fmi2OK && target != nullptr) {
          require(*target == nullptr, "fmi2FreeFMUstate left the pointer set");
          states_[k].erase(std::find(states_[k].begin(), states_[k].end(), nullptr));
        }
        break;
      }
      case kSerialize: {
        fmi2FMUstate* target = pick_state(k, in);
        int bogus = 0;
        fmi2FMUstate state = target != nullptr ? *target : &bogus;
        std::size_t size = 0;
        log.begin();
        if (check(k, fmi2SerializedFMUstateSize(c, state, &size), "fmi2SerializedFMUstateSize") != fmi2OK) break;
        const std::size_t asked = in.byte() < 230 ? size : size + (in.byte() % 9) - 4;
        std::vector<fmi2Byte> bytes(std::max<std::size_t>(asked, 1));
        log.begin();
        if (check(k, fmi2SerializeFMUstate(c, state, bytes.data(), asked), "fmi2SerializeFMUstate") == fmi2OK) {
          require(asked == size, "fmi2SerializeFMUstate accepted a wrong size");
          blobs_.emplace_back(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(size));
        }
        break;
      }
      case kDeserialize: {
        std::vector<fmi2Byte> blob;
        const std::uint8_t source = in.byte();
        const std::uint8_t index = in.byte();
        if (!blobs_.empty() && source < 220) {
          const auto& b = blobs_[index % blobs_.size()];
          blob.assign(b.begin(), b.end());
          // Damage it: flip bytes, cut it short or lengthen it.
          const int damage = in.byte() % 4;
          for (int i = 0; i < damage && !blob.empty(); ++i) {
            blob[in.below(blob.size())] ^= static_cast<fmi2Byte>(in.byte() | 1);
          }
          if (in.byte() < 20 && !blob.empty()) blob.resize(in.below(blob.size()));
        } else {
          const std::string text = in.text(64);
          blob.assign(text.begin(), text.end());
        }
        fmi2FMUstate* target = pick_state(k, in);
        fmi2FMUstate fresh = nullptr;
        log.begin();
        const fmi2Status s = check(k, fmi2DeSerializeFMUstate(c, blob.data(), blob.size(), target ? target : &fresh),
                                   "fmi2DeSerializeFMUstate");
        if (s == fmi2OK && target == nullptr) states_[k].push_back(fresh);
        break;
      }
      case kTerminate:
        log.begin();
        check(k, fmi2Terminate(c), "fmi2Terminate");
        break;
      case kReset:
        log.begin();
        if (check(k, fmi2Reset(c), "fmi2Reset") == fmi2OK) time_[k] = 0.0;
        break;
      case kDebugLogging: {
        std::vector<std::string> names;
        const std::size_t n = in.below(3);
        for (std::size_t i = 0; i < n; ++i) {
          const std::uint8_t b = in.byte();
          if (b < 100 && !fmu.log_categories.empty()) names.push_back(fmu.log_categories[b % fmu.log_categories.size()]);
          else if (b < 200) names.push_back(b & 1 ? "logAll" : "logEvents");
          else names.push_back(in.text(12));
        }
        std::vector<fmi2String> pointers;
        for (const auto& s : names) pointers.push_back(s.c_str());
        if (!pointers.empty() && in.byte() > 240) pointers[0] = nullptr;
        const bool on = in.flag();
        const bool null = n > 0 && in.byte() > 245;
        log.begin();
        const fmi2Status s = check(k, fmi2SetDebugLogging(c, on, n, null ? nullptr : pointers.data()), "fmi2SetDebugLogging");
        if (s == fmi2OK && !on) log.all_categories_on = false;
        if (s == fmi2OK && on && n == 0) log.all_categories_on = true;
        break;
      }
      case kStatus: {
        const int kind = fuzzed_integer(in) % 6;  // any int: 4, 5 and negative ones are not kinds
        const bool null = in.byte() > 240;
        fmi2Status status_value;
        fmi2Real real_value;
        fmi2Integer integer_value;
        fmi2Boolean boolean_value;
        fmi2String string_value;
        log.begin();
        switch (in.byte() % 5) {
          case 0: check(k, lwr_fuzz_get_status(c, kind, null ? nullptr : &status_value), "fmi2GetStatus"); break;
          case 1: check(k, lwr_fuzz_get_real_status(c, kind, null ? nullptr : &real_value), "fmi2GetRealStatus"); break;
          case 2: check(k, lwr_fuzz_get_integer_status(c, kind, null ? nullptr : &integer_value), "fmi2GetIntegerStatus"); break;
          case 3: check(k, lwr_fuzz_get_boolean_status(c, kind, null ? nullptr : &boolean_value), "fmi2GetBooleanStatus"); break;
          case 4: check(k, lwr_fuzz_get_string_status(c, kind, null ? nullptr : &string_value), "fmi2GetStringStatus"); break;
        }
        break;
      }
      case kUnsupported: {
        const fmi2ValueReference vr[2] = {pick(in, fmu.reals), pick(in, fmu.reals)};
        const fmi2Real values[2] = {fuzzed_real(in), fuzzed_real(in)};
        fmi2Real out[2] = {};
        const fmi2Integer order[2] = {1, fuzzed_integer(in)};
        log.begin();
        switch (in.byte() % 4) {
          case 0:
            check(k, fmi2GetDirectionalDerivative(c, vr, 1, vr + 1, 1, values, out), "fmi2GetDirectionalDerivative");
            break;
          case 1: check(k, fmi2SetRealInputDerivatives(c, vr, 2, order, values), "fmi2SetRealInputDerivatives"); break;
          case 2: check(k, fmi2GetRealOutputDerivatives(c, vr, 2, order, out), "fmi2GetRealOutputDerivatives"); break;
          case 3: check(k, fmi2CancelStep(c), "fmi2CancelStep"); break;
        }
        break;
      }
      case kOpCount: break;
    }
  }

  CallLog log_[2];
  fmi2CallbackFunctions callbacks_[2];
  fmi2Component c_[2] = {nullptr, nullptr};
  double time_[2] = {0.0, 0.0};
  std::vector<fmi2FMUstate> states_[2];
  std::vector<Bytes> blobs_;
  int steps_ = 0;
};

/// Writes programs: each operation is (instance, operation, its argument bytes).
class Program {
 public:
  Program& op(Op o, std::initializer_list<std::uint8_t> args = {}, int instance = 0) {
    bytes.push_back(static_cast<std::uint8_t>(instance));
    bytes.push_back(o);
    bytes.insert(bytes.end(), args);
    return *this;
  }
  /// fmi2Instantiate, fmi2SetupExperiment(no tolerance, start 0, no stop time), enter and exit
  /// Initialization Mode.
  Program& initialize(int instance = 0) {
    return op(kInstantiate, {0}, instance).op(kSetup, {0, 0, 1, 0, 0}, instance).op(kEnter, {}, instance)
        .op(kExit, {}, instance);
  }
  /// Every Real input at `scale` times a pattern in [-1, 1] (fuzzed_real's table entry).
  Program& inputs(std::uint8_t scale, int instance = 0) {
    op(kSetInputs, {scale}, instance);
    for (std::size_t i = 0; i < fmu_under_test().real_inputs.size(); ++i) bytes.push_back(static_cast<std::uint8_t>(3 * i + 1));
    return *this;
  }
  /// n steps of 1 ms.
  Program& run(std::uint8_t n, int instance = 0) { return op(kRun, {static_cast<std::uint8_t>(n - 1), 1}, instance); }
  Bytes bytes;
};

}  // namespace

std::vector<Bytes> generated_seeds() {
  std::vector<Bytes> seeds;
  // initialise, then 20 steps of 1 ms
  seeds.push_back(Program().initialize().run(20).bytes);
  // inputs at a scale of 10 (table entry 5), steps, read four Reals
  seeds.push_back(Program().initialize().inputs(5).run(10).op(kGetReal, {4, 0, 0, 0, 1, 0, 2, 0, 3}).bytes);
  // save a state, step, serialize the state, deserialize it unchanged, set it, step again
  seeds.push_back(Program().initialize().run(5).op(kGetState, {0, 0}).run(5).op(kSerialize, {100, 0, 0})
                      .op(kDeserialize, {0, 0, 0, 255, 0, 0}).op(kSetState, {0, 1}).run(5).bytes);
  // a parameter (the first Real and Integer) before initialisation; initialise with a
  // tolerance of 1e-6, step, terminate, reset, initialise again
  seeds.push_back(Program().op(kInstantiate, {0}).op(kSetReal, {0, 0, 1, 3}).op(kSetInteger, {0, 0, 0, 1})
                      .op(kSetup, {1, 11, 1, 0, 0}).op(kEnter).op(kExit).run(10).op(kTerminate).op(kReset)
                      .op(kSetup, {0, 0, 1, 0, 0}).op(kEnter).op(kExit).run(3).bytes);
  // two instances side by side, logging on, status queries, the unsupported functions, a
  // foreign state
  seeds.push_back(Program().initialize(0).initialize(1).op(kDebugLogging, {1, 150, 1}).run(5, 1).op(kGetState, {0, 0}, 1)
                      .op(kStatus, {3, 0, 1}).op(kStatus, {4, 0, 3}).op(kUnsupported, {0, 0, 0, 0, 1, 1, 1, 0})
                      .op(kSetState, {210, 0}).op(kGetString, {0, 0, 0, 0, 0}).bytes);
  // a step of 1e300 s (discarded or refused) and what follows it
  seeds.push_back(Program().initialize().op(kDoStep, {1, 17}).op(kStatus, {3, 0, 1}).op(kDoStep, {0})
                      .op(kReset).op(kGetReal, {1, 0, 0}).bytes);
  return seeds;
}

}  // namespace lwr::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  lwr::fuzz::ByteReader in(data, size);
  lwr::fuzz::Session session;
  session.run(in);
  return 0;
}
