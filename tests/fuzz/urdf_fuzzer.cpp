// The URDF reader and the chain assembly, on any text, then the dynamics of what they accept.
// The reader and the assembly may only refuse with a DescriptionError that names the file;
// what they accept has finite numbers, positive masses, unit joint axes and joints between
// links of the description, and the dynamics of the accepted chain run on it (under the
// sanitizers: no out-of-range access, no undefined arithmetic).
#include <cmath>
#include <string>

#include "fuzz_support.hpp"
#include "lwr/physics/chain.hpp"
#include "lwr/physics/dynamics.hpp"
#include "lwr/physics/robot_description.hpp"

namespace lwr::fuzz {
std::vector<Bytes> generated_seeds() { return {}; }  // the seeds are the project's URDFs
}  // namespace lwr::fuzz

namespace {

using namespace lwr::physics;
using lwr::fuzz::require;

bool finite_pose(const Pose& X) { return X.R.allFinite() && X.p.allFinite(); }

void check_description(const RobotDescription& d) {
  for (const LinkDescription& link : d.links) {
    if (link.inertial) {
      require(std::isfinite(link.inertial->mass) && link.inertial->mass > 0.0,
              "an accepted link mass is not finite and positive");
      require(link.inertial->inertia.allFinite(), "an accepted inertia is not finite");
      require(finite_pose(link.inertial->origin), "an accepted inertial origin is not finite");
    }
    for (const CollisionShape& shape : link.collisions) {
      require(finite_pose(shape.origin) && std::isfinite(shape.radius) && std::isfinite(shape.length) &&
                  shape.size.allFinite(),
              "an accepted collision shape is not finite");
    }
  }
  for (const JointDescription& joint : d.joints) {
    require(finite_pose(joint.origin), "an accepted joint origin is not finite");
    require(joint.axis.allFinite() && std::abs(joint.axis.norm() - 1.0) < 1e-9,
            "an accepted joint axis is not a unit vector");
    require(d.find_link(joint.parent) != nullptr && d.find_link(joint.child) != nullptr,
            "an accepted joint names a link that is not in the description");
    for (double v : {joint.lower, joint.upper, joint.effort, joint.velocity, joint.damping, joint.friction}) {
      require(std::isfinite(v), "an accepted joint number is not finite");
    }
  }
}

void run_dynamics(const SerialChain& chain) {
  const int n = chain.dof();
  if (n == 0 || n > 64) return;
  Workspace ws(chain);
  const VectorX q = VectorX::Constant(n, 0.3);
  const VectorX qd = VectorX::Constant(n, -0.2);
  const VectorX zero = VectorX::Zero(n);
  VectorX tau(n), qdd(n), passive(n);
  MatrixX M(n, n), J(6, n);
  forward_kinematics(chain, ws, q, qd);
  for (int i = 0; i < n; ++i) {
    (void)com_pose(chain, ws, i);
    (void)com_twist(chain, ws, i);
    link_jacobian(chain, ws, i, J);
  }
  (void)flange_pose(chain, ws);
  (void)kinetic_energy(chain, ws);
  (void)potential_energy(chain, ws);
  rnea(chain, ws, q, qd, zero, nullptr, tau);
  aba(chain, ws, q, qd, tau, nullptr, qdd);
  crba(chain, ws, q, M);
  gravity_torques(chain, ws, q, tau);
  (void)passive_torques(chain, q, qd, passive);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const RobotDescription description = parse_urdf(text, "fuzzed.urdf");
    check_description(description);
    const SerialChain chain = SerialChain::from_description(description);
    run_dynamics(chain);
  } catch (const DescriptionError& e) {
    require(std::string(e.what()).find("fuzzed.urdf") != std::string::npos,
            "a refusal does not name the file");
  }
  return 0;
}
