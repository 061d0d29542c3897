#include "master/system.hpp"

#include <map>

#include "master/error.hpp"

namespace lwr::master {
namespace {

std::string effective_unit(const ModelDescription& md, const ScalarVariable& v) {
  if (!v.unit.empty() || v.declared_type.empty()) return v.unit;
  for (const auto& t : md.type_definitions) {
    if (t.name == v.declared_type) return t.unit;
  }
  return {};
}

}  // namespace

ValueType value_type_of(VariableType type) {
  switch (type) {
    case VariableType::real: return ValueType::real;
    case VariableType::integer:
    case VariableType::enumeration: return ValueType::integer;
    case VariableType::boolean: return ValueType::boolean;
    case VariableType::string: return ValueType::string;
  }
  return ValueType::real;
}

std::unique_ptr<System> System::from_fmu(const std::filesystem::path& fmu_file,
                                         const LogSettings& log, const ExtractionLimits& limits) {
  std::unique_ptr<System> system(new System());
  system->qualified_names_ = false;
  auto fmu = Fmu::load(fmu_file, limits);
  const std::string name = fmu->model_description().model_name;
  system->default_experiment_ = fmu->model_description().default_experiment;
  auto slave = std::make_unique<FmuSlave>(fmu, name, log);
  system->components_.push_back({name, fmu, std::move(slave)});
  return system;
}

std::unique_ptr<System> System::from_structure(const SystemStructure& structure,
                                               const LogSettings& log,
                                               const ExtractionLimits& limits) {
  std::unique_ptr<System> system(new System());
  system->default_experiment_ = structure.default_experiment;
  system->default_algorithm_ = structure.algorithm;
  for (const auto& c : structure.components) {
    std::shared_ptr<Fmu> fmu;
    try {
      fmu = Fmu::load(c.fmu_file, limits);
    } catch (const Error& e) {
      throw Error("component \"" + c.name + "\": " + e.what());
    }
    auto slave = std::make_unique<FmuSlave>(fmu, c.name, log);
    system->components_.push_back({c.name, fmu, std::move(slave)});
    const ModelDescription& md = fmu->model_description();

    // Each declared connector must be a variable of the FMU with that causality, type, unit.
    for (const auto& k : c.connectors) {
      const ScalarVariable* v = md.find_variable(k.name);
      const std::string where = "component \"" + c.name + "\", connector \"" + k.name + "\" (line " +
                                std::to_string(k.line) + "): ";
      if (v == nullptr) throw Error(where + "the FMU has no variable of that name");
      if (k.kind != "inout" && k.kind != to_string(v->causality)) {
        throw Error(where + "declared kind \"" + k.kind + "\" but the FMU variable's causality is \"" +
                    to_string(v->causality) + "\"");
      }
      if (k.type && *k.type != v->type) {
        throw Error(where + "declared " + to_string(*k.type) + " but the FMU variable is a " +
                    to_string(v->type));
      }
      const std::string unit = effective_unit(md, *v);
      if (!k.unit.empty() && !unit.empty() && k.unit != unit) {
        throw Error(where + "declared the unit \"" + k.unit + "\" but the FMU variable's is \"" +
                    unit + "\"");
      }
    }
    for (const auto& p : c.parameters) {
      const std::string name = c.name + "." + p.name;
      const ScalarVariable* v = md.find_variable(p.name);
      if (v == nullptr) {
        throw Error("component \"" + c.name + "\", parameter binding (line " +
                    std::to_string(p.line) + "): the FMU has no variable \"" + p.name + "\"");
      }
      if (v->type != p.type && !(v->type == VariableType::enumeration && p.type == VariableType::integer)) {
        throw Error("parameter binding of " + name + " (line " + std::to_string(p.line) +
                    "): a " + to_string(p.type) + " value for a " + to_string(v->type) + " variable");
      }
      system->set_start_value(name, p.value);
    }
  }
  for (const auto& connection : structure.connections) system->connect(connection);

  check_connections(system->connections_, system->feedthroughs(),
                    [&](const VariableId& id) { return system->name_of(id); });
  return system;
}

void System::connect(const SsdConnection& c) {
  const std::string where = "connection " + c.start_element + "." + c.start_connector + " -> " +
                            c.end_element + "." + c.end_connector + " (line " +
                            std::to_string(c.line) + "): ";
  auto variable = [&](const std::string& element, const std::string& connector) {
    try {
      return find(element + "." + connector);
    } catch (const Error& e) {
      throw Error(where + e.what());
    }
  };
  const Variable source = variable(c.start_element, c.start_connector);
  const Variable target = variable(c.end_element, c.end_connector);
  const ScalarVariable& s = *source.variable;
  const ScalarVariable& t = *target.variable;
  if (s.causality != Causality::output) {
    throw Error(where + "the start " + name_of(source) + " is not an output (its causality is " +
                to_string(s.causality) + ")");
  }
  if (t.causality != Causality::input) {
    throw Error(where + "the end " + name_of(target) + " is not an input (its causality is " +
                to_string(t.causality) + ")");
  }
  if (s.type != t.type) {
    throw Error(where + "a " + to_string(s.type) + " cannot feed a " + to_string(t.type));
  }
  const std::string su = effective_unit(components_[source.component].fmu->model_description(), s);
  const std::string tu = effective_unit(components_[target.component].fmu->model_description(), t);
  if (!su.empty() && !tu.empty() && su != tu) {
    throw Error(where + "the units differ: \"" + su + "\" and \"" + tu + "\"");
  }
  connections_.push_back({id_of(source), id_of(target)});
}

std::vector<Slave*> System::slaves() const {
  std::vector<Slave*> list;
  for (const auto& c : components_) list.push_back(c.slave.get());
  return list;
}

std::vector<Feedthrough> System::feedthroughs() const {
  std::vector<Feedthrough> list;
  for (std::size_t k = 0; k < components_.size(); ++k) {
    const ModelDescription& md = components_[k].fmu->model_description();
    auto id = [&](const ScalarVariable& v) {
      return VariableId{k, value_type_of(v.type), v.value_reference};
    };
    for (const auto& u : md.model_structure.outputs) {
      const ScalarVariable& output = md.variables.at(u.index - 1);
      if (u.dependencies) {
        for (std::size_t d : *u.dependencies) {
          const ScalarVariable& input = md.variables.at(d - 1);
          if (input.causality == Causality::input) list.push_back({id(input), id(output)});
        }
      } else {
        // No dependencies attribute: FMI 2.0 says the output may depend on every input.
        for (const auto& input : md.variables) {
          if (input.causality == Causality::input) list.push_back({id(input), id(output)});
        }
      }
    }
  }
  return list;
}

VariableId System::id_of(const Variable& v) const {
  return {v.component, value_type_of(v.variable->type), v.variable->value_reference};
}

std::string System::name_of(const Variable& v) const {
  return qualified_names_ ? components_[v.component].name + "." + v.variable->name
                          : v.variable->name;
}

std::string System::name_of(const VariableId& id) const {
  if (id.slave < components_.size()) {
    for (const auto& v : components_[id.slave].fmu->model_description().variables) {
      if (value_type_of(v.type) == id.type && v.value_reference == id.reference) {
        return name_of(Variable{id.slave, &v});
      }
    }
  }
  return "(unknown variable " + std::to_string(id.reference) + ")";
}

System::Variable System::find(const std::string& name) const {
  if (!qualified_names_) {
    const ScalarVariable* v = components_.front().fmu->model_description().find_variable(name);
    if (v == nullptr) throw Error("the FMU has no variable \"" + name + "\"");
    return {0, v};
  }
  const auto dot = name.find('.');
  if (dot == std::string::npos) {
    throw Error("\"" + name + "\" is not of the form INSTANCE.VARIABLE");
  }
  const std::string instance = name.substr(0, dot);
  const std::string variable = name.substr(dot + 1);
  for (std::size_t k = 0; k < components_.size(); ++k) {
    if (components_[k].name != instance) continue;
    const ScalarVariable* v = components_[k].fmu->model_description().find_variable(variable);
    if (v == nullptr) {
      throw Error("the component \"" + instance + "\" has no variable \"" + variable + "\"");
    }
    return {k, v};
  }
  throw Error("there is no component \"" + instance + "\" (in \"" + name + "\")");
}

void System::set_start_value(const std::string& name, const std::string& value) {
  const Variable target = find(name);
  const ScalarVariable& v = *target.variable;
  const auto initial = effective_initial(v);
  const bool settable = v.variability != Variability::constant &&
                        v.causality != Causality::independent &&
                        (v.causality == Causality::input ||
                         (initial && (*initial == Initial::exact || *initial == Initial::approx)));
  if (!settable) {
    throw Error("cannot set a start value for " + name + ": it is " + to_string(v.causality) + ", " +
                to_string(v.variability) +
                (initial ? std::string(", initial=") + to_string(*initial) : std::string()) +
                ", so the FMU computes it");
  }
  Slave& slave = *components_[target.component].slave;
  const fmi2ValueReference vr = v.value_reference;
  const std::string bad = "the start value \"" + value + "\" for " + name + " is not a ";
  switch (v.type) {
    case VariableType::real: {
      auto x = parse_double(value);
      if (!x) throw Error(bad + "number");
      slave.set_real(&vr, 1, &*x);
      break;
    }
    case VariableType::integer:
    case VariableType::enumeration: {
      auto x = parse_integer(value);
      if (!x || *x < -2147483648LL || *x > 2147483647LL) throw Error(bad + "32-bit integer");
      const int i = static_cast<int>(*x);
      slave.set_integer(&vr, 1, &i);
      break;
    }
    case VariableType::boolean: {
      auto x = parse_boolean(value);
      if (!x) throw Error(bad + "boolean (true, false, 1, 0)");
      const int b = *x ? fmi2True : fmi2False;
      slave.set_boolean(&vr, 1, &b);
      break;
    }
    case VariableType::string:
      slave.set_string(&vr, 1, &value);
      break;
  }
}

std::vector<ObservedVariable> System::observed_outputs() const {
  std::vector<ObservedVariable> list;
  for (std::size_t k = 0; k < components_.size(); ++k) {
    for (const auto& v : components_[k].fmu->model_description().variables) {
      if (v.causality != Causality::output || v.type == VariableType::string) continue;
      list.push_back({components_[k].slave.get(), value_type_of(v.type), v.value_reference,
                      name_of(Variable{k, &v})});
    }
  }
  return list;
}

}  // namespace lwr::master
