#pragma once
// A small, valid FMI 2.0 model description for the parser and validation tests, and a way to
// change one piece of it.
#include <string>

namespace lwr::master::testing {

inline std::string valid_model_description() {
  return R"xml(<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Spring" guid="{1234}" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Spring" canHandleVariableCommunicationStepSize="true"
                canGetAndSetFMUstate="true"/>
  <UnitDefinitions>
    <Unit name="m"><DisplayUnit name="mm"/></Unit>
    <Unit name="N"/>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Position"><Real unit="m"/></SimpleType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent"><Real/></ScalarVariable>
    <ScalarVariable name="k" valueReference="1" causality="parameter" variability="fixed"><Real start="100" unit="N"/></ScalarVariable>
    <ScalarVariable name="F" valueReference="2" causality="input"><Real start="0" unit="N"/></ScalarVariable>
    <ScalarVariable name="x" valueReference="3" causality="output" initial="exact"><Real declaredType="Position" start="0.1" displayUnit="mm"/></ScalarVariable>
    <ScalarVariable name="v" valueReference="4" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="der(v)" valueReference="5"><Real derivative="5"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="6" causality="output" variability="discrete"><Integer/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="7" dependencies="3"/>
    </Outputs>
    <Derivatives>
      <Unknown index="6" dependencies="3 4"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
)xml";
}

/// `text` with the first `from` replaced by `to` (the test fails loudly if `from` is absent).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) return "<not found: " + from + ">";
  return text.replace(at, from.size(), to);
}

}  // namespace lwr::master::testing
