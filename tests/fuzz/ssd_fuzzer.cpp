// The master's .ssd reader on any text: it refuses with a master Error naming the file, or
// returns a structure whose components have distinct names and a source resolved below the
// .ssd's folder (or written absolute), and a known algorithm. What the connections name and
// the experiment's times are checked later, against the loaded FMUs (System::connect) and
// when the time grid is made (TimeGrid), both with a master Error.
#include <set>
#include <string>

#include "fuzz_support.hpp"
#include "master/error.hpp"
#include "master/system_structure.hpp"

namespace lwr::fuzz {
std::vector<Bytes> generated_seeds() { return {}; }  // the seeds are resources/scenarios/*.ssd
}  // namespace lwr::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lwr::master;
  using lwr::fuzz::require;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path folder = "/nonexistent/fuzz";
  SystemStructure s;
  try {
    s = parse_system_structure(text, folder, "fuzzed.ssd");
  } catch (const Error& e) {
    require(std::string(e.what()).rfind("fuzzed.ssd", 0) == 0,
            "a refusal does not start with the file's name");
    return 0;
  }
  std::set<std::string> names;
  for (const SsdComponent& c : s.components) {
    require(!c.name.empty(), "a component without a name was accepted");
    require(names.insert(c.name).second, "two components of the same name were accepted");
    require(!c.source.empty(), "a component without a source was accepted");
    require(c.fmu_file.is_absolute() || c.fmu_file.string().rfind(folder.string(), 0) == 0,
            "a relative source was not resolved against the .ssd's folder");
  }
  if (s.algorithm) {
    require(*s.algorithm == "gauss-seidel" || *s.algorithm == "jacobi" || *s.algorithm == "adaptive",
            "an unknown algorithm was accepted");
  }
  return 0;
}
