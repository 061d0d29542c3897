#pragma once
// The part of SSP 1.0 System Structure Description (.ssd) that people write by hand, as plain
// data: one System of FMU Components (source = path of the .fmu relative to the .ssd) with
// their Connectors, inline ParameterBindings, Connections between components, and the
// DefaultExperiment with the step size (and optionally the algorithm) in an annotation:
//
//   <ssd:DefaultExperiment startTime="0" stopTime="1">
//     <ssc:Annotations>
//       <ssc:Annotation type="org.lwr-cosim">
//         <lwr:CoSimulation stepSize="1e-3" algorithm="gauss-seidel"/>
//       </ssc:Annotation>
//     </ssc:Annotations>
//   </ssd:DefaultExperiment>
//
// The same annotation may carry the adaptive algorithm's settings and the power bonds, each a
// set of ports that pair an effort with a flow (see master/README.md, "Power bonds"):
//
//   <lwr:CoSimulation algorithm="adaptive" stepSize="1e-3" outputInterval="1e-3"
//                     energyTolerance="1e-4" relativeEnergyTolerance="0" minStepSize="1e-6"
//                     maxStepSize="1e-3" outputVariables="arm.q[*] contact.max_penetration"/>
//   <lwr:PowerBond name="link[1]">
//     <lwr:Port effort="contact.body[1].f[1]" flow="arm.link[1].v[1]"
//               appliedEffort="arm.link[1].port_f[1]"/>
//   </lwr:PowerBond>
//
// Elements are matched by local name, so any namespace prefixes work. What is outside this
// subset (nested systems, system-level connectors, external parameter files, signal
// dictionaries) is refused with an error rather than ignored.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "master/model_description.hpp"

namespace lwr::master {

struct SsdConnector {
  std::string name;
  std::string kind;                   ///< input, output, parameter, calculatedParameter, ...
  std::optional<VariableType> type;   ///< from the ssc:Real/Integer/... child, if any
  std::string unit;
  int line = 0;
};

struct SsdParameter {
  std::string name;  ///< the FMU variable it sets
  VariableType type = VariableType::real;
  std::string value;
  int line = 0;
};

struct SsdComponent {
  std::string name;
  std::string source;             ///< as written
  std::filesystem::path fmu_file; ///< resolved against the .ssd's folder
  std::vector<SsdConnector> connectors;
  std::vector<SsdParameter> parameters;
  int line = 0;
};

struct SsdConnection {
  std::string start_element;
  std::string start_connector;
  std::string end_element;
  std::string end_connector;
  int line = 0;
};

/// One port of a power bond: names written "element.connector".
struct SsdBondPort {
  std::string effort;          ///< an output whose connection feeds the flow's element
  std::string flow;            ///< an output whose connection feeds the effort's element
  std::string applied_effort;  ///< optional: an output of the flow's element, the effort it applied
  int line = 0;
};

struct SsdPowerBond {
  std::string name;
  std::vector<SsdBondPort> ports;
  int line = 0;
};

struct SystemStructure {
  std::string name;
  std::string system_name;
  std::vector<SsdComponent> components;
  std::vector<SsdConnection> connections;
  DefaultExperiment default_experiment;  ///< start, stop, and step size from the annotation
  std::optional<std::string> algorithm;  ///< "gauss-seidel", "jacobi" or "adaptive" from the annotation
  std::optional<double> output_interval;            ///< [s]
  std::optional<double> energy_tolerance;           ///< [J] per step and bond
  std::optional<double> relative_energy_tolerance;  ///< of the energy through the bond in the step
  std::optional<double> min_step_size, max_step_size;  ///< [s]
  /// Patterns of the variables to record (--output-variables), from a space-separated list.
  std::vector<std::string> output_variables;
  std::vector<SsdPowerBond> bonds;
};

/// Parses .ssd text; `directory` resolves the component sources, `origin` names the file.
SystemStructure parse_system_structure(const std::string& xml_text,
                                       const std::filesystem::path& directory,
                                       const std::string& origin);
SystemStructure read_system_structure(const std::filesystem::path& ssd_file);

}  // namespace lwr::master
