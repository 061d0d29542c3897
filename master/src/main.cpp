#include <iostream>

#include "master/cli.hpp"

int main(int argc, char* argv[]) { return lwr::master::run_cli(argc, argv, std::cout, std::cerr); }
