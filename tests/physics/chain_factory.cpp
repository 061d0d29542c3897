#include "chain_factory.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace lwr::physics::testing {

std::string arm_urdf_path() { return std::string(LWR_RESOURCES_DIR) + "/kuka_lwr4plus.urdf"; }

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string arm_with_gripper_urdf() {
  std::string urdf = read_text(arm_urdf_path());
  const std::string gripper = R"(
  <joint name="gripper_mount" type="fixed">
    <origin xyz="0 0 0.025" rpy="0 0 0.3"/>
    <parent link="lwr_7_link"/>
    <child link="gripper_link"/>
  </joint>
  <link name="gripper_link">
    <inertial>
      <origin xyz="0.005 0 0.06" rpy="0.1 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0009" ixy="0" ixz="0" iyy="0.0008" iyz="0" izz="0.0003"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><box size="0.06 0.08 0.12"/></geometry>
    </collision>
  </link>
)";
  const auto end = urdf.rfind("</robot>");
  urdf.insert(end, gripper);
  return urdf;
}

std::string pendulum_urdf(const PendulumParameters& p) {
  std::ostringstream s;
  s.precision(17);
  s << R"(<robot name="pendulum"><link name="base"/>)"
    << R"(<joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 1 0"/></joint>)"
    << R"(<link name="l1"><inertial><origin xyz="0 0 )" << -p.c1 << R"("/><mass value=")" << p.m1
    << R"("/><inertia ixx="0.01" iyy=")" << p.I1 << R"(" izz="0.01"/></inertial></link>)"
    << R"(<joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0 0 )" << -p.l1
    << R"("/><axis xyz="0 1 0"/></joint>)"
    << R"(<link name="l2"><inertial><origin xyz="0 0 )" << -p.c2 << R"("/><mass value=")" << p.m2
    << R"("/><inertia ixx="0.01" iyy=")" << p.I2 << R"(" izz="0.01"/></inertial></link></robot>)";
  return s.str();
}

std::string generated_chain_urdf(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const char* axes[] = {"0 0 1", "0 1 0", "1 0 0", "0 -1 0"};
  std::ostringstream s;
  s.precision(17);
  s << "<robot name=\"chain" << n << "\"><link name=\"link0\"/>";
  for (int i = 1; i <= n; ++i) {
    s << "<joint name=\"joint" << i << "\" type=\"revolute\"><parent link=\"link" << i - 1 << "\"/><child link=\"link"
      << i << "\"/><origin xyz=\"" << 0.02 * uni(rng) << " " << 0.02 * uni(rng) << " " << 0.1 + 0.02 * uni(rng)
      << "\" rpy=\"" << 0.3 * uni(rng) << " " << 0.3 * uni(rng) << " " << 0.3 * uni(rng) << "\"/><axis xyz=\""
      << axes[i % 4] << "\"/><limit lower=\"-2.5\" upper=\"2.5\" effort=\"100\" velocity=\"2\"/></joint>";
    // A physical inertia: principal moments from a random box, rotated by the origin's rpy.
    const double a = 0.03 + 0.02 * uni(rng), b = 0.04 + 0.02 * uni(rng), c = 0.08 + 0.02 * uni(rng);
    const double m = 1.0 + 0.5 * uni(rng);
    s << "<link name=\"link" << i << "\"><inertial><origin xyz=\"" << 0.01 * uni(rng) << " " << 0.01 * uni(rng)
      << " " << 0.05 + 0.01 * uni(rng) << "\" rpy=\"" << uni(rng) << " " << uni(rng) << " " << uni(rng)
      << "\"/><mass value=\"" << m << "\"/><inertia ixx=\"" << m * (b * b + c * c) / 12 << "\" ixy=\""
      << 1e-5 * uni(rng) << "\" ixz=\"" << 1e-5 * uni(rng) << "\" iyy=\"" << m * (a * a + c * c) / 12
      << "\" iyz=\"" << 1e-5 * uni(rng) << "\" izz=\"" << m * (a * a + b * b) / 12 << "\"/></inertial></link>";
  }
  s << "</robot>";
  return s.str();
}

std::string aligned_chain_urdf(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const char* axes[] = {"0 0 1", "0 1 0", "1 0 0", "0 -1 0", "-1 0 0", "0 0 -1"};
  const char* rpys[] = {"0 0 0", "1.5707963267948966 0 0", "0 1.5707963267948966 0", "0 0 -1.5707963267948966",
                        "3.141592653589793 0 0"};
  std::ostringstream s;
  s.precision(17);
  s << "<robot name=\"aligned" << n << "\"><link name=\"link0\"/>";
  for (int i = 1; i <= n; ++i) {
    const bool prismatic = i % 3 == 0;
    std::string offset = "0 0 0";
    const double d = 0.08 + 0.04 * uni(rng);
    if (i % 3 == 0) offset = std::to_string(d) + " 0 0";
    else if (i % 3 == 1) offset = "0 " + std::to_string(d) + " 0";
    else offset = "0 0 " + std::to_string(d);
    s << "<joint name=\"joint" << i << "\" type=\"" << (prismatic ? "prismatic" : "revolute") << "\"><parent link=\"link"
      << i - 1 << "\"/><child link=\"link" << i << "\"/><origin xyz=\"" << offset << "\" rpy=\"" << rpys[i % 5]
      << "\"/><axis xyz=\"" << axes[(i * 7) % 6] << "\"/><limit lower=\"" << (prismatic ? -0.3 : -2.5) << "\" upper=\""
      << (prismatic ? 0.3 : 2.5) << "\" effort=\"100\" velocity=\"2\"/></joint>";
    const double a = 0.03 + 0.02 * uni(rng), b = 0.04 + 0.02 * uni(rng), c = 0.08 + 0.02 * uni(rng);
    const double m = 1.0 + 0.5 * uni(rng);
    s << "<link name=\"link" << i << "\"><inertial><origin xyz=\"" << 0.02 * uni(rng) << " " << 0.02 * uni(rng) << " "
      << 0.05 + 0.01 * uni(rng) << "\" rpy=\"" << uni(rng) << " " << uni(rng) << " " << uni(rng) << "\"/><mass value=\"" << m
      << "\"/><inertia ixx=\"" << m * (b * b + c * c) / 12 << "\" ixy=\"0\" ixz=\"0\" iyy=\"" << m * (a * a + c * c) / 12
      << "\" iyz=\"0\" izz=\"" << m * (a * a + b * b) / 12 << "\"/></inertial></link>";
  }
  s << "</robot>";
  return s.str();
}

State random_state(const SerialChain& chain, std::mt19937& rng) {
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const int n = chain.dof();
  State x{VectorX(n), VectorX(n), VectorX(n), VectorX(n)};
  for (int i = 0; i < n; ++i) {
    const auto& lim = chain.joints[i].limit;
    const double half = lim.upper > lim.lower ? 0.5 * (lim.upper - lim.lower) : M_PI;
    const double mid = lim.upper > lim.lower ? 0.5 * (lim.upper + lim.lower) : 0.0;
    x.q[i] = mid + half * uni(rng);
    x.qd[i] = 2.0 * uni(rng);
    x.qdd[i] = 5.0 * uni(rng);
    x.tau[i] = 20.0 * uni(rng);
  }
  return x;
}

}  // namespace lwr::physics::testing
