#pragma once
// The lwr-cosim command line: git-style subcommands with fmusim/FMPy-style options.
//
//   lwr-cosim run SYSTEM.ssd [options]      simulate a system of FMUs
//   lwr-cosim run-single MODEL.fmu [options] simulate one FMU
//   lwr-cosim inspect MODEL.fmu              print model information and variables
//   lwr-cosim validate MODEL.fmu             check the model description; exit code = problems
//
// Exit codes: 0 success, 1 error, 2 bad command line, 130 interrupted by SIGINT/SIGTERM;
// validate exits with the number of problems (at most 125).
#include <iosfwd>

namespace lwr::master {

/// Runs the command line; writes results to files, messages to `out` and `err`.
int run_cli(int argc, const char* const argv[], std::ostream& out, std::ostream& err);

}  // namespace lwr::master
