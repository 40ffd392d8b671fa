// foresight: compile building maps and run the finding/following tools.
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  foresight::cli::Args args(argv + 1, argv + argc);
  return foresight::cli::run_main(args, std::cout, std::cerr);
}
