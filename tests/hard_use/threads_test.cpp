// The arm and the contact world coupled by hand, one system per thread, several threads at
// once: no FMU may keep state outside its instance. The threads instantiate at the same moment
// (each test runs in a fresh process, so that includes the FMUs' first instantiation), step
// into contact under pseudo-random torques, save, serialize and restore their states, and must
// give exactly what one system alone gives. scripts/sanitize runs it under ThreadSanitizer.
#include <gtest/gtest.h>

#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "fmu_test_support.hpp"

namespace {

using lwr::fmu::testing::FmuBinary;
using lwr::fmu::testing::FmuInstance;
using lwr::fmu::testing::ModelDescription;

constexpr int kLinks = 7;
constexpr double kStep = 1e-3;   // [s]
constexpr int kSteps = 700;      // the arm reaches the table at 0.48 s
constexpr int kSaveAt = 300;     // the state saved, serialized and restored
constexpr int kRestoreAt = 500;

struct Fmu {
  Fmu(const char* binary_path, const char* description, const char* directory)
      : binary(binary_path),
        md(lwr::fmu::testing::read_model_description(description)),
        resources(lwr::fmu::testing::file_uri(std::string(directory) + "/resources")) {}
  FmuBinary binary;
  ModelDescription md;
  std::string resources;
};

const Fmu& arm() {
  static const Fmu fmu(LWR_FMU_BINARY_LwrArm, LWR_FMU_MODEL_DESCRIPTION_LwrArm, LWR_FMU_DIR_LwrArm);
  return fmu;
}
const Fmu& contact() {
  static const Fmu fmu(LWR_FMU_BINARY_ContactWorld, LWR_FMU_MODEL_DESCRIPTION_ContactWorld, LWR_FMU_DIR_ContactWorld);
  return fmu;
}

std::string indexed(const std::string& base, int k, const char* part, int i) {
  return base + "[" + std::to_string(k) + "]." + part + "[" + std::to_string(i) + "]";
}

/// Joint torque of joint j at step n [N.m]: a fixed pseudo-random sequence, the same in every
/// thread, bounded by 5 N.m, changing every 50 steps.
double torque(int n, int j) {
  std::uint64_t x = static_cast<std::uint64_t>(n / 50) * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(j) * 0xBF58476D1CE4E5B9ull;
  x ^= x >> 31;
  x *= 0x94D049BB133111EBull;
  x ^= x >> 29;
  return 5.0 * (static_cast<double>(x % 2001) / 1000.0 - 1.0);
}

/// One coupled system: the arm's link poses and twists into the contact world, its wrenches
/// back into the arm, the arm stepped first (as arm_on_table.ssd does).
class System {
 public:
  System()
      : arm_(std::make_unique<FmuInstance>(arm().binary, arm().md.guid, arm().resources, true)),
        contact_(std::make_unique<FmuInstance>(contact().binary, contact().md.guid, contact().resources, true)) {}

  bool initialize() {
    if (arm_->component() == nullptr || contact_->component() == nullptr) return false;
    const auto& a = arm().md;
    const auto& c = contact().md;
    // resources/scenarios/arm_on_table.ssd's settings
    bool ok = arm_->set_real(a.vr("q[2]"), -0.3) == fmi2OK && arm_->set_integer(a.vr("solver"), 0) == fmi2OK;
    for (int j = 1; j <= kLinks; ++j) {
      ok = ok && arm_->set_real(a.vr("damping[" + std::to_string(j) + "]"), 0.5) == fmi2OK &&
           arm_->set_real(a.vr("coulomb[" + std::to_string(j) + "]"), 0.3) == fmi2OK;
    }
    ok = ok && contact_->set_real(c.vr("contact_stiffness"), 1e8) == fmi2OK &&
         contact_->set_real(c.vr("contact_exponent"), 1.5) == fmi2OK &&
         contact_->set_real(c.vr("contact_damping"), 2.0) == fmi2OK &&
         contact_->set_real(c.vr("friction_velocity"), 0.01) == fmi2OK;
    ok = ok && arm_->initialize() == fmi2OK && contact_->initialize() == fmi2OK;
    for (int k = 1; k <= kLinks; ++k) {
      for (const auto& [part, n] : {std::pair{"p", 3}, std::pair{"quat", 4}, std::pair{"w", 3}, std::pair{"v", 3}}) {
        for (int i = 1; i <= n; ++i) {
          link_outputs_.push_back(a.vr(indexed("link", k, part, i)));
          body_inputs_.push_back(c.vr(indexed("body", k, part, i)));
        }
      }
      for (const char* part : {"t", "f"}) {
        for (int i = 1; i <= 3; ++i) {
          body_wrenches_.push_back(c.vr(indexed("body", k, part, i)));
          link_wrenches_.push_back(a.vr(indexed("link", k, part, i)));
        }
      }
    }
    for (int j = 1; j <= kLinks; ++j) {
      tau_.push_back(a.vr("tau[" + std::to_string(j) + "]"));
      q_.push_back(a.vr("q[" + std::to_string(j) + "]"));
    }
    return ok;
  }

  /// Step n, from t = n h; false when a call did not return fmi2OK.
  bool step(int n) {
    std::vector<double> motion(link_outputs_.size()), wrench(body_wrenches_.size()), tau(kLinks);
    const auto& f = arm().binary;
    const auto& g = contact().binary;
    bool ok = f.fmi2GetReal(arm_->component(), link_outputs_.data(), link_outputs_.size(), motion.data()) == fmi2OK;
    ok = ok && g.fmi2SetReal(contact_->component(), body_inputs_.data(), body_inputs_.size(), motion.data()) == fmi2OK;
    ok = ok && g.fmi2GetReal(contact_->component(), body_wrenches_.data(), body_wrenches_.size(), wrench.data()) == fmi2OK;
    for (int j = 0; j < kLinks; ++j) tau[j] = torque(n, j);
    ok = ok && f.fmi2SetReal(arm_->component(), link_wrenches_.data(), link_wrenches_.size(), wrench.data()) == fmi2OK;
    ok = ok && f.fmi2SetReal(arm_->component(), tau_.data(), tau_.size(), tau.data()) == fmi2OK;
    ok = ok && arm_->do_step(n * kStep, kStep) == fmi2OK && contact_->do_step(n * kStep, kStep) == fmi2OK;
    return ok;
  }

  std::vector<double> joint_angles() const {
    std::vector<double> q(kLinks);
    arm().binary.fmi2GetReal(arm_->component(), q_.data(), q_.size(), q.data());
    return q;
  }

  /// Both FMUs' states, through fmi2SerializeFMUstate and back.
  bool save() {
    return round_trip(*arm_, arm().binary, arm_state_) && round_trip(*contact_, contact().binary, contact_state_);
  }
  bool restore() {
    return arm().binary.fmi2SetFMUstate(arm_->component(), arm_state_) == fmi2OK &&
           contact().binary.fmi2SetFMUstate(contact_->component(), contact_state_) == fmi2OK;
  }
  ~System() {
    if (arm_state_ != nullptr) arm().binary.fmi2FreeFMUstate(arm_->component(), &arm_state_);
    if (contact_state_ != nullptr) contact().binary.fmi2FreeFMUstate(contact_->component(), &contact_state_);
  }

  std::string log() const { return arm_->log_text() + contact_->log_text(); }

 private:
  static bool round_trip(FmuInstance& instance, const FmuBinary& f, fmi2FMUstate& out) {
    fmi2FMUstate state = nullptr;
    std::size_t size = 0;
    if (f.fmi2GetFMUstate(instance.component(), &state) != fmi2OK ||
        f.fmi2SerializedFMUstateSize(instance.component(), state, &size) != fmi2OK) {
      return false;
    }
    std::vector<fmi2Byte> bytes(size);
    const bool ok = f.fmi2SerializeFMUstate(instance.component(), state, bytes.data(), size) == fmi2OK &&
                    f.fmi2DeSerializeFMUstate(instance.component(), bytes.data(), size, &out) == fmi2OK;
    f.fmi2FreeFMUstate(instance.component(), &state);
    return ok;
  }

  std::unique_ptr<FmuInstance> arm_, contact_;
  std::vector<fmi2ValueReference> link_outputs_, body_inputs_, body_wrenches_, link_wrenches_, tau_, q_;
  fmi2FMUstate arm_state_ = nullptr, contact_state_ = nullptr;
};

/// Lets `count` threads go on together (std::barrier is C++20).
class StartLine {
 public:
  explicit StartLine(int count) : waiting_(count) {}
  void arrive_and_wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    if (--waiting_ == 0) {
      go_.notify_all();
      return;
    }
    go_.wait(lock, [this] { return waiting_ == 0; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable go_;
  int waiting_;
};

struct Outcome {
  bool ok = false;
  std::vector<double> q_at_restore;  ///< joint angles when the state is restored
  std::vector<double> q_end;         ///< at the end, after redoing steps kSaveAt..kSteps
  std::vector<double> q_end_first;   ///< ... and at the end of the first pass up to kRestoreAt
  std::string log;
};

/// Runs one system; `start` (if any) makes every thread instantiate at the same moment.
Outcome run(StartLine* start) {
  if (start != nullptr) start->arrive_and_wait();
  Outcome out;
  System s;
  auto failed = [&](const std::string& what) {
    out.log = what + "\n" + s.log();
    return out;
  };
  if (!s.initialize()) return failed("initialisation failed");
  for (int n = 0; n < kRestoreAt; ++n) {
    if (n == kSaveAt && !s.save()) return failed("saving the states failed");
    if (!s.step(n)) return failed("step " + std::to_string(n) + " failed");
  }
  out.q_end_first = s.joint_angles();
  if (!s.restore()) return failed("restoring the states failed");
  out.q_at_restore = s.joint_angles();
  for (int n = kSaveAt; n < kSteps; ++n) {
    if (!s.step(n)) return failed("step " + std::to_string(n) + " after the restore failed");
  }
  out.q_end = s.joint_angles();
  out.ok = true;
  return out;
}

bool bit_identical(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(Threads, CoupledArmAndContactSystemsInParallelThreadsMatchOneAlone) {
  constexpr int kThreads = 3;
  StartLine start(kThreads);
  std::vector<Outcome> outcomes(kThreads);
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i) threads.emplace_back([&, i] { outcomes[i] = run(&start); });
  for (auto& t : threads) t.join();
  const Outcome alone = run(nullptr);
  ASSERT_TRUE(alone.ok) << alone.log;
  // The arm did move and restoring the state did go back in time.
  EXPECT_GT(std::abs(alone.q_end[1] - (-0.3)), 0.1);
  EXPECT_FALSE(bit_identical(alone.q_at_restore, alone.q_end_first));
  for (int i = 0; i < kThreads; ++i) {
    ASSERT_TRUE(outcomes[i].ok) << "thread " << i << ": " << outcomes[i].log;
    EXPECT_TRUE(bit_identical(outcomes[i].q_at_restore, alone.q_at_restore)) << "thread " << i;
    EXPECT_TRUE(bit_identical(outcomes[i].q_end_first, alone.q_end_first)) << "thread " << i;
    EXPECT_TRUE(bit_identical(outcomes[i].q_end, alone.q_end)) << "thread " << i;
  }
}

}  // namespace
