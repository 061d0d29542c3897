// lwr-cosim on systems with power bonds, built from the project's FMUs: the Newton's cradle (two
// MassSpringDampers and the ContactWorld) and the arm against the ContactWorld. Bonds that pair
// the wrong units, name a missing variable or lack a connection are refused before anything
// runs, naming the bond, its line and the variables; a tolerance that cannot be met above the
// minimum step is a warning and the run completes with every row; --output-variables and
// --output-interval refuse what they cannot do; and the adaptive run reports its steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "master/input.hpp"
#include "master/temporary_directory.hpp"
#include "process.hpp"

namespace lwr::master {
namespace {

#ifdef LWR_CONTACT_FMU
const char* const contact_fmu = LWR_CONTACT_FMU;
#else
const char* const contact_fmu = "";
#endif
#ifdef LWR_ARM_FMU
const char* const arm_fmu = LWR_ARM_FMU;
#else
const char* const arm_fmu = "";
#endif

/// The result file: its header and its rows as text fields.
struct Csv {
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;
  bool whole = false;  ///< every line ends in a newline and has as many fields as the header
  std::vector<double> column(const std::string& name) const {
    std::vector<double> values;
    const auto at = std::find(names.begin(), names.end(), name);
    if (at == names.end()) return values;
    for (const auto& r : rows) values.push_back(std::strtod(r[static_cast<std::size_t>(at - names.begin())].c_str(), nullptr));
    return values;
  }
};

Csv read_csv(const std::filesystem::path& file) {
  const std::string text = testing::slurp(file);
  Csv csv;
  csv.whole = !text.empty() && text.back() == '\n';
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  csv.names = split_csv_line(line);
  while (std::getline(in, line)) {
    csv.rows.push_back(split_csv_line(line));
    if (csv.rows.back().size() != csv.names.size()) csv.whole = false;
  }
  return csv;
}

/// The cradle of resources/scenarios/newtons_cradle.ssd, with `bonds` in its annotation.
std::string cradle_ssd(const std::string& fmus, const std::string& bonds, const std::string& settings,
                       bool connect_spring_velocity = true) {
  auto block = [&](const char* name, const char* C, const char* x0, const char* v0) {
    return std::string(R"(      <ssd:Component name=")") + name + R"(" source=")" + fmus + R"(/MassSpringDamper.fmu">
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
            <ssv:Parameter name="I"><ssv:Real value="1"/></ssv:Parameter>
            <ssv:Parameter name="C"><ssv:Real value=")" + C + R"("/></ssv:Parameter>
            <ssv:Parameter name="R"><ssv:Real value="0"/></ssv:Parameter>
            <ssv:Parameter name="x0"><ssv:Real value=")" + x0 + R"("/></ssv:Parameter>
            <ssv:Parameter name="v0"><ssv:Real value=")" + v0 + R"("/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
)";
  };
  auto connection = [](const char* a, const char* ac, const char* b, const char* bc) {
    return std::string(R"(      <ssd:Connection startElement=")") + a + R"(" startConnector=")" + ac +
           R"(" endElement=")" + b + R"(" endConnector=")" + bc + "\"/>\n";
  };
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="cradle"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:lwr="https://github.com/lwr-cosim/lwr-cosim">
  <ssd:System name="cradle">
    <ssd:Elements>
)" + block("spring_block", "1", "0", "0") +
         block("free_block", "0", "-0.3", "1") + R"(      <ssd:Component name="contact" source=")" + fmus +
         R"(/ContactWorld.fmu">
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
            <ssv:Parameter name="scene"><ssv:String value="scenes/cradle.xml"/></ssv:Parameter>
            <ssv:Parameter name="contact_stiffness"><ssv:Real value="1e4"/></ssv:Parameter>
            <ssv:Parameter name="contact_exponent"><ssv:Real value="1"/></ssv:Parameter>
            <ssv:Parameter name="contact_damping"><ssv:Real value="0"/></ssv:Parameter>
            <ssv:Parameter name="friction_coefficient"><ssv:Real value="0"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
)" + connection("spring_block", "x", "contact", "body[1].p[1]") +
         (connect_spring_velocity ? connection("spring_block", "v", "contact", "body[1].v[1]") : std::string()) +
         connection("free_block", "x", "contact", "body[2].p[1]") +
         connection("free_block", "v", "contact", "body[2].v[1]") +
         connection("contact", "body[1].f[1]", "spring_block", "F") +
         connection("contact", "body[2].f[1]", "free_block", "F") + R"(    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="0.3">
    <ssc:Annotations>
      <ssc:Annotation type="org.lwr-cosim">
        )" + settings + "\n" + bonds + R"(      </ssc:Annotation>
    </ssc:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
)";
}

const char* const cradle_bonds = R"(        <lwr:PowerBond name="spring_block">
          <lwr:Port effort="contact.body[1].f[1]" flow="spring_block.v"/>
        </lwr:PowerBond>
        <lwr:PowerBond name="free_block">
          <lwr:Port effort="contact.body[2].f[1]" flow="free_block.v"/>
        </lwr:PowerBond>
)";

const char* const adaptive_settings =
    R"(<lwr:CoSimulation algorithm="adaptive" stepSize="1e-3" outputInterval="0.01" energyTolerance="1e-6"/>)";

/// The 1-based line of `what` in `text`.
int line_of(const std::string& text, const std::string& what) {
  const auto at = text.find(what);
  return at == std::string::npos ? -1 : 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

class BondCliTest : public ::testing::Test {
 public:
  void SetUp() override {
    for (const char* fmu : {LWR_TEST_FMU, contact_fmu}) {
      if (!std::filesystem::exists(fmu)) GTEST_SKIP() << "no FMU at \"" << fmu << "\" (MassSpringDamper and ContactWorld)";
    }
    scratch_ = std::make_unique<TemporaryDirectory>("lwr-cli-bonds-test-");
    capture_ = scratch_->path() / "capture";
    std::filesystem::create_directory(capture_);
    fmus_ = scratch_->path() / "fmus";
    std::filesystem::create_directory(fmus_);
    std::filesystem::copy_file(LWR_TEST_FMU, fmus_ / "MassSpringDamper.fmu");
    std::filesystem::copy_file(contact_fmu, fmus_ / "ContactWorld.fmu");
  }
  testing::ProcessResult lwr_cosim(const std::vector<std::string>& args) {
    return testing::run_program(LWR_COSIM_EXE, args, scratch_->path(), capture_, scratch_->path());
  }
  /// Writes `text` as NAME.ssd and runs it, the result going to out.csv.
  testing::ProcessResult run(const std::string& name, const std::string& text, std::vector<std::string> extra = {}) {
    std::ofstream(scratch_->path() / (name + ".ssd"), std::ios::trunc) << text;
    std::filesystem::remove(scratch_->path() / "out.csv");
    std::vector<std::string> args = {"run", name + ".ssd", "--output-file", "out.csv"};
    args.insert(args.end(), extra.begin(), extra.end());
    return lwr_cosim(args);
  }
  std::string fmus() const { return fmus_.string(); }
  std::filesystem::path out() const { return scratch_->path() / "out.csv"; }

 protected:
  std::unique_ptr<TemporaryDirectory> scratch_;
  std::filesystem::path capture_, fmus_;
};

// ---- bonds refused when the system is built: nothing runs, no result file ----

struct BadBond {
  std::string port;     ///< the <lwr:Port .../> of bond "spring_block"
  std::string message;  ///< what stderr says after the bond and its line
};

TEST_F(BondCliTest, RefusesBondsThatAreNotAPowerOrMissAVariableOrAConnection) {
  const std::vector<BadBond> cases = {
      // force x position is an energy, not a power
      {R"(<lwr:Port effort="contact.body[1].f[1]" flow="spring_block.x"/>)",
       "the effort contact.body[1].f[1] [N] times the flow spring_block.x [m] is not a power [W]"},
      {R"(<lwr:Port effort="contact.body[1].f[7]" flow="spring_block.v"/>)",
       "the effort \"contact.body[1].f[7]\": the component \"contact\" has no variable \"body[1].f[7]\""},
      {R"(<lwr:Port effort="contact.body[1].f[1]" flow="block.v"/>)",
       "the flow \"block.v\": there is no component \"block\""},
      // body 2's force goes to the free block, not to the spring block
      {R"(<lwr:Port effort="contact.body[2].f[1]" flow="spring_block.v"/>)",
       "no connection takes the effort contact.body[2].f[1] to component \"spring_block\""},
      {R"(<lwr:Port effort="spring_block.F" flow="contact.body[1].f[1]"/>)",
       "the effort spring_block.F is not a Real output"},
      {R"(<lwr:Port effort="contact.body[1].f[1]" flow="spring_block.v" appliedEffort="free_block.x"/>)",
       "the applied effort free_block.x is not a Real output of component \"spring_block\""},
  };
  for (const BadBond& c : cases) {
    const std::string bond = "        <lwr:PowerBond name=\"spring_block\">\n          " + c.port + "\n        </lwr:PowerBond>\n";
    const std::string text = cradle_ssd(fmus(), bond, adaptive_settings);
    const auto r = run("bad", text);
    EXPECT_EQ(r.exit_code, 1) << c.port << "\n" << r.err;
    const std::string where = "power bond \"spring_block\" (line " + std::to_string(line_of(text, c.port)) + "): ";
    EXPECT_NE(r.err.find("lwr-cosim: error: " + where + c.message), std::string::npos)
        << "expected \"" << where << c.message << "\" in:\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(out())) << "a result file for a system that was refused";
  }
  // The velocity's connection taken out: the flow no longer reaches the effort's side.
  const std::string bond = std::string("        <lwr:PowerBond name=\"spring_block\">\n          ") +
                           R"(<lwr:Port effort="contact.body[1].f[1]" flow="spring_block.v"/>)" + "\n        </lwr:PowerBond>\n";
  const auto r = run("unconnected", cradle_ssd(fmus(), bond, adaptive_settings, false));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("no connection takes the flow spring_block.v to component \"contact\""), std::string::npos) << r.err;
}

TEST_F(BondCliTest, RefusesAForcePairedWithAnAngularVelocity) {
  if (!std::filesystem::exists(arm_fmu)) GTEST_SKIP() << "the arm FMU (target LwrArm_fmu) is not part of this build";
  std::filesystem::copy_file(arm_fmu, fmus_ / "LwrArm.fmu");
  // Link 1's twist to the ContactWorld and its wrench back, the bond pairing f[1] with w[1].
  std::string connections;
  for (const char* v : {"w[1]", "v[1]"})
    connections += std::string(R"(      <ssd:Connection startElement="arm" startConnector="link[1].)") + v +
                   R"(" endElement="contact" endConnector="body[1].)" + v + "\"/>\n";
  for (const char* f : {"t[1]", "f[1]"})
    connections += std::string(R"(      <ssd:Connection startElement="contact" startConnector="body[1].)") + f +
                   R"(" endElement="arm" endConnector="link[1].)" + f + "\"/>\n";
  const std::string port = R"(<lwr:Port effort="contact.body[1].f[1]" flow="arm.link[1].w[1]"/>)";
  const std::string text = R"(<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="arm_link"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:lwr="https://github.com/lwr-cosim/lwr-cosim">
  <ssd:System name="arm_link">
    <ssd:Elements>
      <ssd:Component name="arm" source="fmus/LwrArm.fmu"/>
      <ssd:Component name="contact" source="fmus/ContactWorld.fmu"/>
    </ssd:Elements>
    <ssd:Connections>
)" + connections + R"(    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="0.01">
    <ssc:Annotations>
      <ssc:Annotation type="org.lwr-cosim">
        <lwr:CoSimulation algorithm="adaptive" stepSize="1e-3"/>
        <lwr:PowerBond name="link[1]">
          )" + port + R"(
        </lwr:PowerBond>
      </ssc:Annotation>
    </ssc:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
)";
  const auto r = run("arm_link", text);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::string expected = "power bond \"link[1]\" (line " + std::to_string(line_of(text, port)) +
                               "): the effort contact.body[1].f[1] [N] times the flow arm.link[1].w[1] [rad/s] is not a "
                               "power [W]: pair a force with a velocity or a moment with an angular velocity";
  EXPECT_NE(r.err.find(expected), std::string::npos) << "expected \"" << expected << "\" in:\n" << r.err;
  EXPECT_FALSE(std::filesystem::exists(out()));
}

// ---- the adaptive run ----

TEST_F(BondCliTest, AnAdaptiveRunRecordsAtTheOutputIntervalAndSummarisesItsSteps) {
  const auto r = run("cradle", cradle_ssd(fmus(), cradle_bonds, adaptive_settings));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::regex summary(
      R"(lwr-cosim: (\d+) steps \((\d+) rejected\), smallest [0-9.e+-]+ s, largest [0-9.e+-]+ s, largest energy residual [0-9.e+-]+ J \([+-][0-9.e+-]+ J in all\)\n)");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(r.err, match, summary)) << r.err;
  EXPECT_GT(std::stoul(match[1]), 30u) << "the collision at 0.2 s takes shorter steps than 0.01 s";
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  const Csv csv = read_csv(out());
  ASSERT_TRUE(csv.whole);
  ASSERT_EQ(csv.rows.size(), 31u);
  for (std::size_t k = 0; k < csv.rows.size(); ++k) EXPECT_EQ(std::strtod(csv.rows[k][0].c_str(), nullptr), static_cast<double>(k) * 0.01) << k;
  // The blocks exchanged their velocities in the collision (free block 1 -> 0, spring block 0 -> 1).
  EXPECT_NEAR(csv.column("free_block.v").back(), 0.0, 0.02);
  EXPECT_NEAR(csv.column("spring_block.v").front(), 0.0, 1e-15);
  EXPECT_GT(csv.column("spring_block.v").back(), 0.9);
}

TEST_F(BondCliTest, TheResidualOfAFixedStepRunIsTheEnergyTheCouplingCreated) {
  // Gauss-Seidel at 1 ms through the collision: the blocks and the contact spring end with more
  // energy than the 0.5 J they started with, and the residuals add up to it (measured: +0.0623 J
  // reported, +0.0632 J gained).
  const std::string settings = R"(<lwr:CoSimulation stepSize="1e-3" algorithm="gauss-seidel"/>)";
  const auto r = run("cradle", cradle_ssd(fmus(), cradle_bonds, settings));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::regex summary(R"(largest energy residual [0-9.e+-]+ J \(([+-][0-9.e+-]+) J in all\))");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(r.err, match, summary)) << r.err;
  const double residual = std::stod(match[1]);
  const Csv csv = read_csv(out());
  auto energy = [&](std::size_t row) {  // I = 1 kg, C = 1 m/N
    const double vs = csv.column("spring_block.v")[row], xs = csv.column("spring_block.x")[row];
    const double vf = csv.column("free_block.v")[row];
    return 0.5 * vs * vs + 0.5 * xs * xs + 0.5 * vf * vf + csv.column("contact.elastic_energy")[row];
  };
  ASSERT_EQ(csv.rows.size(), 301u);
  EXPECT_DOUBLE_EQ(energy(0), 0.5);
  const double gained = energy(300) - energy(0);
  EXPECT_GT(gained, 0.05);
  EXPECT_NEAR(residual / gained, 1.0, 0.03) << "residuals " << residual << " J, gained " << gained << " J";
}

TEST_F(BondCliTest, AToleranceThatCannotBeMetAboveTheMinimumStepIsAWarningAndEveryRowIsKept) {
  const auto r = run("cradle", cradle_ssd(fmus(), cradle_bonds, adaptive_settings),
                     {"--energy-tolerance", "1e-15", "--min-step-size", "1e-3"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("lwr-cosim: warning: at t="), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is above the tolerance at the minimum step 0.001 s; accepted"), std::string::npos) << r.err;
  const std::regex summary(R"(lwr-cosim: \d+ steps .*; (\d+) steps above the tolerance at the minimum step\n)");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(r.err, match, summary)) << r.err;
  EXPECT_GT(std::stoul(match[1]), 0u);
  const Csv csv = read_csv(out());
  EXPECT_TRUE(csv.whole);
  ASSERT_EQ(csv.rows.size(), 31u);
  EXPECT_EQ(csv.rows.back()[0], "0.3");
}

TEST_F(BondCliTest, TheAdaptiveAlgorithmRefusesASystemWithoutBonds) {
  const auto r = run("cradle", cradle_ssd(fmus(), "", adaptive_settings));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("the adaptive algorithm controls the energy residual of power bonds, and the system declares none"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find(" steps ("), std::string::npos) << "a summary of a run that did not start:\n" << r.err;
  EXPECT_FALSE(std::filesystem::exists(out())) << "refused before the result file is written";
  const auto single = lwr_cosim({"run-single", (fmus_ / "MassSpringDamper.fmu").string(), "--algorithm", "adaptive",
                                 "--output-file", "out.csv"});
  EXPECT_EQ(single.exit_code, 1) << single.err;
  EXPECT_NE(single.err.find("the system declares none"), std::string::npos) << single.err;
}

// ---- output variables and interval ----

TEST_F(BondCliTest, OutputVariablesChooseTheColumnsAndAPatternThatMatchesNothingIsAnError) {
  const std::string text = cradle_ssd(fmus(), cradle_bonds, adaptive_settings);
  auto r = run("cradle", text, {"--output-variables", "spring_block.?", "contact.body[1].f[*]", "free_block.x0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Csv csv = read_csv(out());
  // In file order; parameters can be recorded too.
  EXPECT_EQ(csv.names, (std::vector<std::string>{"time", "spring_block.F", "spring_block.x", "spring_block.v",
                                                 "spring_block.I", "spring_block.C", "spring_block.R", "free_block.x0",
                                                 "contact.body[1].f[1]", "contact.body[1].f[2]", "contact.body[1].f[3]"}))
      << "header";
  r = run("cradle", text, {"--output-variables", "spring_block.x", "spring_block.q*"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("the output variable pattern \"spring_block.q*\" matches no variable"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out())) << "refused before the result file is written";
  // Without a pattern the list is a bad command line.
  r = run("cradle", text, {"--output-variables", "--stop-time", "0.1"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST_F(BondCliTest, AFixedStepOutputIntervalMustBeAWholeNumberOfSteps) {
  const std::string fmu = (fmus_ / "MassSpringDamper.fmu").string();
  auto run_single = [&](std::vector<std::string> extra, const std::string& file) {
    std::vector<std::string> args = {"run-single", fmu, "--stop-time", "0.5", "--step-size", "1e-3", "--start-value",
                                     "x0", "0.1", "--output-file", file};
    args.insert(args.end(), extra.begin(), extra.end());
    return lwr_cosim(args);
  };
  auto r = run_single({"--output-interval", "1.5e-3"}, "out.csv");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("the output interval 0.0015 s is not a whole number of steps of 0.001 s"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out())) << "refused before the result file is written";
  // A whole number: every tenth row of the run without it, the same numbers.
  r = run_single({"--output-interval", "0.01"}, "every10.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_single({}, "every.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv every10 = read_csv(scratch_->path() / "every10.csv"), every = read_csv(scratch_->path() / "every.csv");
  ASSERT_EQ(every.rows.size(), 501u);
  ASSERT_EQ(every10.rows.size(), 51u);
  for (std::size_t k = 0; k < every10.rows.size(); ++k) EXPECT_EQ(every10.rows[k], every.rows[10 * k]) << k;
}

}  // namespace
}  // namespace lwr::master
