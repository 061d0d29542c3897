// The master's modelDescription.xml reader and its validation, on any text. The reader may
// only refuse with a master Error that names the file; a description that validates must
// hold what the master then relies on without checking again (indices in range, outputs
// listed that are outputs, start values that parse as their type).
#include <string>

#include "fuzz_support.hpp"
#include "master/error.hpp"
#include "master/model_description.hpp"
#include "master/validation.hpp"

namespace lwr::fuzz {

std::vector<Bytes> generated_seeds() { return {}; }  // the seeds are the project's descriptions

namespace {

using namespace lwr::master;

void check_validated(const ModelDescription& md) {
  const std::size_t n = md.variables.size();
  auto in_range = [n](std::size_t index) { return index >= 1 && index <= n; };
  for (const auto* list : {&md.model_structure.outputs, &md.model_structure.derivatives,
                           &md.model_structure.initial_unknowns}) {
    for (const Unknown& u : *list) {
      require(in_range(u.index), "a validated ModelStructure index is out of range");
      if (u.dependencies) {
        for (std::size_t d : *u.dependencies) {
          require(in_range(d), "a validated dependency index is out of range");
        }
        if (u.dependencies_kind) {
          require(u.dependencies_kind->size() == u.dependencies->size(),
                  "validated dependenciesKind and dependencies differ in length");
        }
      }
    }
  }
  for (const Unknown& u : md.model_structure.outputs) {
    require(md.variables[u.index - 1].causality == Causality::output,
            "a validated Outputs entry is not an output");
  }
  for (const ScalarVariable& v : md.variables) {
    require(md.find_variable(v.name) == &v, "validated variable names are not unique");
    if (v.derivative) require(in_range(*v.derivative), "a validated derivative index is out of range");
    (void)effective_initial(v);
    if (!v.start) continue;
    switch (v.type) {
      case VariableType::real:
        require(parse_double(*v.start).has_value(), "a Real start value does not parse");
        break;
      case VariableType::integer:
      case VariableType::enumeration:
        require(parse_integer(*v.start).has_value(), "an Integer start value does not parse");
        break;
      case VariableType::boolean:
        require(parse_boolean(*v.start).has_value(), "a Boolean start value does not parse");
        break;
      case VariableType::string: break;
    }
  }
}

}  // namespace
}  // namespace lwr::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lwr::master;
  const std::string text(reinterpret_cast<const char*>(data), size);
  ModelDescription md;
  try {
    md = parse_model_description(text, "fuzzed.xml");
  } catch (const Error& e) {
    lwr::fuzz::require(std::string(e.what()).rfind("fuzzed.xml", 0) == 0,
                       "a refusal does not start with the file's name");
    return 0;
  }
  if (validate(md).empty()) lwr::fuzz::check_validated(md);
  return 0;
}
