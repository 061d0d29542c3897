// main() of a fuzz target built without libFuzzer: runs the target on its generated seeds and
// on every file named on the command line (folders are read recursively, in name order). A
// broken invariant or a crash fails the process, and so the ctest test. Naming a folder or a
// file that is not there, or finding no input at all, is an error too: a replay of nothing
// would pass whatever the code does.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_support.hpp"

namespace {

void run(const lwr::fuzz::Bytes& input) { LLVMFuzzerTestOneInput(input.data(), input.size()); }

lwr::fuzz::Bytes read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "cannot read %s\n", path.c_str());
    std::exit(1);
  }
  return lwr::fuzz::Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

int main(int argc, char** argv) {
  LLVMFuzzerInitialize(&argc, &argv);
  std::size_t count = 0;
  for (const lwr::fuzz::Bytes& seed : lwr::fuzz::generated_seeds()) {
    run(seed);
    ++count;
  }
  const std::size_t generated = count;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path path = argv[i];
    std::vector<std::filesystem::path> files;
    if (std::filesystem::is_directory(path)) {
      for (const auto& entry : std::filesystem::recursive_directory_iterator(path)) {
        if (entry.is_regular_file() && entry.path().filename().string().front() != '.') {
          files.push_back(entry.path());
        }
      }
      std::sort(files.begin(), files.end());
    } else if (std::filesystem::is_regular_file(path)) {
      files.push_back(path);
    } else {
      std::fprintf(stderr, "%s: no such file or folder\n", path.c_str());
      return 1;
    }
    for (const auto& file : files) {
      std::printf("%s\n", file.c_str());
      std::fflush(stdout);
      run(read_file(file));
      ++count;
    }
  }
  if (count == 0) {
    std::fprintf(stderr, "no input to replay\n");
    return 1;
  }
  std::printf("replayed %zu inputs (%zu generated, %zu files): no invariant broken\n", count,
              generated, count - generated);
  return 0;
}
