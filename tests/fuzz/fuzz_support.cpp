#include "fuzz_support.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace lwr::fuzz {

void require(bool ok, std::string_view what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz invariant broken: %.*s\n", static_cast<int>(what.size()), what.data());
  std::fflush(stderr);
  std::abort();
}

}  // namespace lwr::fuzz

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* directory = std::getenv("LWR_FUZZ_WRITE_SEEDS");
  if (directory == nullptr || *directory == '\0') return 0;
  std::filesystem::create_directories(directory);
  const auto seeds = lwr::fuzz::generated_seeds();
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "generated-%03zu", i);
    std::ofstream out(std::filesystem::path(directory) / name, std::ios::binary);
    out.write(reinterpret_cast<const char*>(seeds[i].data()),
              static_cast<std::streamsize>(seeds[i].size()));
    if (!out) {
      std::fprintf(stderr, "cannot write the seed %s in %s\n", name, directory);
      std::exit(1);
    }
  }
  std::fprintf(stderr, "wrote %zu generated seeds to %s\n", seeds.size(), directory);
  std::exit(0);
}
