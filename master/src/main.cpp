#include <malloc.h>

#include <iostream>

#include "master/cli.hpp"

int main(int argc, char* argv[]) {
  // A run's start allocates and frees blocks of hundreds of kB (archives, model descriptions,
  // variable tables) that glibc would map and unmap one by one, each time paying fresh zero
  // pages: kept on the heap instead, the default scenario starts with 280 fewer page faults and
  // 4-5 ms less CPU (3 % of its run). The process's own setting, so in main, not in the library.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
  mallopt(M_TOP_PAD, 16 << 20);
  return lwr::master::run_cli(argc, argv, std::cout, std::cerr);
}
