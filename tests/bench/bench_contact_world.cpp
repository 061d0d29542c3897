// The ContactWorld's cost per communication point on the arm falling onto the table, in free
// flight and resting, replayed from a result CSV of arm_on_table (see contact_world_replay.hpp).
//
//   bench_contact_world RESULT.csv [--fmu DIR] [--repeats N] [--segment flight|resting|whole|all]
//
// RESULT.csv: `lwr-cosim run build/scenarios/arm_on_table.ssd --output-file RESULT.csv`.
// --fmu: an unpacked ContactWorld FMU (default: the one this build makes), so that two
// versions can be timed on the same rows. Prints, per segment, the median CPU time per call
// over the repeats (the first repeat, which also checks the wrenches against the recorded
// ones, is not timed when there are more), the contact points per call, and how far the
// wrenches are from the recorded ones.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "contact_world_replay.hpp"

int main(int argc, char** argv) {
  using namespace lwr::bench;
  std::string csv, fmu_dir = LWR_FMU_DIR_ContactWorld, segment = "all";
  int repeats = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_contact_world: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--fmu") fmu_dir = value();
    else if (a == "--repeats") repeats = std::atoi(value().c_str());
    else if (a == "--segment") segment = value();
    else if (!a.empty() && a[0] != '-' && csv.empty()) csv = a;
    else {
      std::fprintf(stderr, "usage: bench_contact_world RESULT.csv [--fmu DIR] [--repeats N] [--segment flight|resting|whole|all]\n");
      return 2;
    }
  }
  if (csv.empty() || repeats < 1 || (segment != "flight" && segment != "resting" && segment != "whole" && segment != "all")) {
    std::fprintf(stderr, "usage: bench_contact_world RESULT.csv [--fmu DIR] [--repeats N] [--segment flight|resting|whole|all]\n");
    return 2;
  }
  try {
    const ContactTrajectory t = read_contact_trajectory(csv);
    struct Segment {
      const char* name;
      double from, to;
    };
    // Free flight: released at rest, first impact at 0.48 s. Resting: the last half second.
    // The whole run: the impacts and the sliding too (once, as a check of every row).
    const double end = t.time.back();
    const Segment segments[] = {{"flight", 0.0, 0.45}, {"resting", end - 0.5, end + 1.0}, {"whole", 0.0, end + 1.0}};
    std::printf("| segment | rows | contacts per call | us per call (median of %d) | max wrench difference | rows not bit for bit |\n",
                repeats);
    std::printf("| --- | ---: | ---: | ---: | ---: | ---: |\n");
    for (const Segment& s : segments) {
      if (segment != "all" && segment != s.name) continue;
      if (segment == "all" && std::string(s.name) == "whole") continue;  // only when asked for
      const ReplayResult r = replay_contact_world(fmu_dir, t, row_at(t, s.from), row_at(t, s.to), repeats);
      std::printf("| %s | %zu | %.2f | %.2f | %.3g | %zu |\n", s.name, r.calls, r.mean_contacts, 1e6 * r.seconds_per_call,
                  r.max_wrench_difference, r.rows_differing);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_contact_world: %s\n", e.what());
    return 1;
  }
  return 0;
}
