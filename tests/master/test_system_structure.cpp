// Parsing the hand-written SSP subset, and refusing what lies outside it.
#include "master/system_structure.hpp"

#include <gtest/gtest.h>

#include "master/error.hpp"
#include "model_description_text.hpp"

namespace lwr::master {
namespace {

using testing::replaced;

const char* const ssd = R"xml(<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="cell"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssd:System name="robot_cell">
    <ssd:Elements>
      <ssd:Component name="arm" source="fmus/LwrArm.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
          <ssd:Connector name="q" kind="output"><ssc:Real unit="rad"/></ssd:Connector>
          <ssd:Connector name="tau" kind="input"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="arm_parameters">
                <ssv:Parameters>
                  <ssv:Parameter name="q0"><ssv:Real value="0.5"/></ssv:Parameter>
                  <ssv:Parameter name="mode"><ssv:Integer value="2"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="wall" source="/opt/fmus/Wall.fmu"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="arm" startConnector="q" endElement="wall" endConnector="q"/>
      <ssd:Connection startElement="wall" startConnector="tau" endElement="arm" endConnector="tau"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0.5" stopTime="2">
    <ssc:Annotations>
      <ssc:Annotation type="org.lwr-cosim">
        <lwr:CoSimulation stepSize="1e-3" algorithm="jacobi"/>
      </ssc:Annotation>
    </ssc:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
)xml";

TEST(SystemStructure, ParsesComponentsConnectorsParametersAndConnections) {
  const auto s = parse_system_structure(ssd, "/work/systems", "cell.ssd");
  EXPECT_EQ(s.name, "cell");
  EXPECT_EQ(s.system_name, "robot_cell");
  ASSERT_EQ(s.components.size(), 2u);
  const auto& arm = s.components[0];
  EXPECT_EQ(arm.name, "arm");
  EXPECT_EQ(arm.fmu_file, std::filesystem::path("/work/systems/fmus/LwrArm.fmu"));
  EXPECT_EQ(s.components[1].fmu_file, std::filesystem::path("/opt/fmus/Wall.fmu"));
  ASSERT_EQ(arm.connectors.size(), 2u);
  EXPECT_EQ(arm.connectors[0].kind, "output");
  EXPECT_EQ(arm.connectors[0].type, VariableType::real);
  EXPECT_EQ(arm.connectors[0].unit, "rad");
  ASSERT_EQ(arm.parameters.size(), 2u);
  EXPECT_EQ(arm.parameters[0].name, "q0");
  EXPECT_EQ(arm.parameters[0].value, "0.5");
  EXPECT_EQ(arm.parameters[1].type, VariableType::integer);
  ASSERT_EQ(s.connections.size(), 2u);
  EXPECT_EQ(s.connections[1].start_element, "wall");
  EXPECT_EQ(s.connections[1].end_connector, "tau");
  EXPECT_EQ(s.default_experiment.start_time, 0.5);
  EXPECT_EQ(s.default_experiment.stop_time, 2.0);
  EXPECT_EQ(s.default_experiment.step_size, 1e-3);
  EXPECT_EQ(s.algorithm, "jacobi");
}

void expect_refused(const std::string& text, const std::string& fragment) {
  try {
    parse_system_structure(text, "/", "cell.ssd");
    ADD_FAILURE() << "accepted; expected: " << fragment;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(SystemStructure, RefusesWhatIsOutsideTheSubset) {
  const std::string t = ssd;
  expect_refused(t.substr(0, 200), "malformed XML");
  expect_refused(replaced(t, "startElement=\"arm\" ", ""), "system's own connectors");
  expect_refused(replaced(t, "<ssd:ParameterBinding>", "<ssd:ParameterBinding source=\"p.ssv\">"),
                 "inline");
  expect_refused(replaced(t, "name=\"wall\" source", "name=\"arm\" source"), "two components");
  expect_refused(replaced(t, "name=\"wall\" source", "name=\"wa.ll\" source"), "has a '.'");
  expect_refused(replaced(t, "source=\"/opt/fmus/Wall.fmu\"", "source=\"http://x/Wall.fmu\""),
                 "not a path");
  expect_refused(replaced(t, "algorithm=\"jacobi\"", "algorithm=\"newton\""), "neither");
  expect_refused(replaced(t, "<ssd:Component name=\"wall\" source=\"/opt/fmus/Wall.fmu\"/>",
                          "<ssd:System name=\"inner\"/>"),
                 "not supported");
}

}  // namespace
}  // namespace lwr::master
