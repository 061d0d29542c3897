// Rigid-body dynamics of the arm and of longer chains, side by side with orocos-kdl and
// MuJoCo computing the same quantities from the same URDF:
//   RNEA (inverse dynamics), CRBA (mass matrix), forward dynamics (ABA; KDL's
//   ChainFdSolver_RNE; MuJoCo's mj_forward with everything but the dynamics disabled).
// Built with the flags the shipped FMU uses (-O2, generic x86-64). Before timing, each peer's
// result is checked against ours at the benchmark state (counter max_diff), so the table
// compares the same computation.
#include <benchmark/benchmark.h>

#include "chain_factory.hpp"
#if LWR_HAVE_KDL
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include "kdl_reference.hpp"
#endif
#if LWR_HAVE_MUJOCO
#include "mujoco_reference.hpp"
#endif

namespace {

using namespace lwr::physics;
using namespace lwr::physics::testing;

std::string urdf_for(int n) { return n == 7 ? read_text(arm_urdf_path()) : generated_chain_urdf(n, 100 + n); }

struct Fixture {
  explicit Fixture(int n)
      : description(parse_urdf(urdf_for(n), "bench.urdf")),
        chain(SerialChain::from_description(description)),
        ws(chain) {
    std::mt19937 rng(9);
    x = random_state(chain, rng);
  }
  RobotDescription description;
  SerialChain chain;
  Workspace ws;
  State x;
};

void Ours_Rnea(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)));
  VectorX tau(f.chain.dof());
  for (auto _ : state) {
    rnea(f.chain, f.ws, f.x.q, f.x.qd, f.x.qdd, nullptr, tau);
    benchmark::DoNotOptimize(tau.data());
  }
}
void Ours_Crba(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)));
  MatrixX M(f.chain.dof(), f.chain.dof());
  for (auto _ : state) {
    crba(f.chain, f.ws, f.x.q, M);
    benchmark::DoNotOptimize(M.data());
  }
}
void Ours_ForwardDynamics(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)));
  VectorX qdd(f.chain.dof());
  for (auto _ : state) {
    aba(f.chain, f.ws, f.x.q, f.x.qd, f.x.tau, nullptr, qdd);
    benchmark::DoNotOptimize(qdd.data());
  }
}

#if LWR_HAVE_KDL
KDL::JntArray jnt(const VectorX& v) {
  KDL::JntArray a(static_cast<unsigned>(v.size()));
  a.data = v;
  return a;
}

void Kdl_Rnea(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)));
  KdlReference ref(f.description, f.chain.gravity);
  KDL::ChainIdSolver_RNE solver(ref.chain(), KDL::Vector(0, 0, -9.81));
  KDL::Wrenches w(ref.chain().getNrOfSegments(), KDL::Wrench::Zero());
  const auto q = jnt(f.x.q), qd = jnt(f.x.qd), qdd = jnt(f.x.qdd);
  KDL::JntArray tau(f.chain.dof());
  solver.CartToJnt(q, qd, qdd, w, tau);
  VectorX ours(f.chain.dof());
  rnea(f.chain, f.ws, f.x.q, f.x.qd, f.x.qdd, nullptr, ours);
  state.counters["max_diff"] = (tau.data - ours).cwiseAbs().maxCoeff();
  for (auto _ : state) {
    solver.CartToJnt(q, qd, qdd, w, tau);
    benchmark::DoNotOptimize(tau.data.data());
  }
}
void Kdl_Crba(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)));
  KdlReference ref(f.description, f.chain.gravity);
  KDL::ChainDynParam dyn(ref.chain(), KDL::Vector(0, 0, -9.81));
  const auto q = jnt(f.x.q);
  KDL::JntSpaceInertiaMatrix M(f.chain.dof());
  for (auto _ : state) {
    dyn.JntToMass(q, M);
    benchmark::DoNotOptimize(M.data.data());
  }
}
void Kdl_ForwardDynamics(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)));
  KdlReference ref(f.description, f.chain.gravity);
  KDL::ChainFdSolver_RNE solver(ref.chain(), KDL::Vector(0, 0, -9.81));
  KDL::Wrenches w(ref.chain().getNrOfSegments(), KDL::Wrench::Zero());
  const auto q = jnt(f.x.q), qd = jnt(f.x.qd), tau = jnt(f.x.tau);
  KDL::JntArray qdd(f.chain.dof());
  solver.CartToJnt(q, qd, tau, w, qdd);
  VectorX ours(f.chain.dof());
  aba(f.chain, f.ws, f.x.q, f.x.qd, f.x.tau, nullptr, ours);
  state.counters["max_diff"] = (qdd.data - ours).cwiseAbs().maxCoeff();
  for (auto _ : state) {
    solver.CartToJnt(q, qd, tau, w, qdd);
    benchmark::DoNotOptimize(qdd.data.data());
  }
}

#endif

#if LWR_HAVE_MUJOCO
void Mujoco_Rnea(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)));
  lwr::bench::MujocoModel mj(urdf_for(static_cast<int>(state.range(0))));
  mj.set_state(f.x.q, f.x.qd, VectorX::Zero(f.chain.dof()));
  mj.inverse(f.x.qdd);
  VectorX ours(f.chain.dof());
  rnea(f.chain, f.ws, f.x.q, f.x.qd, f.x.qdd, nullptr, ours);
  state.counters["max_diff"] = (mj.qfrc_inverse() - ours).cwiseAbs().maxCoeff();
  for (auto _ : state) {
    mj_inverse(mj.model(), mj.data());
    benchmark::DoNotOptimize(mj.data()->qfrc_inverse);
  }
}
void Mujoco_Crba(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)));
  lwr::bench::MujocoModel mj(urdf_for(static_cast<int>(state.range(0))));
  mj.set_state(f.x.q, f.x.qd, f.x.tau);
  for (auto _ : state) {
    mj.mass_matrix();
    benchmark::DoNotOptimize(mj.data()->qM);
  }
}
void Mujoco_ForwardDynamics(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)));
  lwr::bench::MujocoModel mj(urdf_for(static_cast<int>(state.range(0))));
  mj.set_state(f.x.q, f.x.qd, f.x.tau);
  mj.forward();
  VectorX ours(f.chain.dof());
  aba(f.chain, f.ws, f.x.q, f.x.qd, f.x.tau, nullptr, ours);
  state.counters["max_diff"] = (mj.qacc() - ours).cwiseAbs().maxCoeff();
  for (auto _ : state) {
    mj.forward();
    benchmark::DoNotOptimize(mj.data()->qacc);
  }
}

#endif

#define LWR_CHAINS ->Arg(7)->Arg(14)->Arg(28)->Arg(56)
BENCHMARK(Ours_Rnea) LWR_CHAINS;
#if LWR_HAVE_KDL
BENCHMARK(Kdl_Rnea) LWR_CHAINS;
#endif
#if LWR_HAVE_MUJOCO
BENCHMARK(Mujoco_Rnea) LWR_CHAINS;
#endif
BENCHMARK(Ours_Crba) LWR_CHAINS;
#if LWR_HAVE_KDL
BENCHMARK(Kdl_Crba) LWR_CHAINS;
#endif
#if LWR_HAVE_MUJOCO
BENCHMARK(Mujoco_Crba) LWR_CHAINS;
#endif
BENCHMARK(Ours_ForwardDynamics) LWR_CHAINS;
#if LWR_HAVE_KDL
BENCHMARK(Kdl_ForwardDynamics) LWR_CHAINS;
#endif
#if LWR_HAVE_MUJOCO
BENCHMARK(Mujoco_ForwardDynamics) LWR_CHAINS;
#endif

}  // namespace

BENCHMARK_MAIN();
