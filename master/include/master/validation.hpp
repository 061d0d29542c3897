#pragma once
// The checks FMPy's validate makes on an FMI 2.0 model description, each problem one sentence
// naming the variable and its line: unique names, legal causality/variability/initial
// combinations, start values where required and absent where forbidden, declared types and
// units, and a ModelStructure whose Outputs, Derivatives and InitialUnknowns match the
// variables and whose indices are in range.
#include <string>
#include <vector>

#include "master/model_description.hpp"

namespace lwr::master {

/// Every problem found; empty when the description is sound.
std::vector<std::string> validate(const ModelDescription& model_description);

}  // namespace lwr::master
