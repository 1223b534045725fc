// brume-clouds-reference: the clouds' reference subcommands on their own, until brume-reference
// dispatches to them (`brume-clouds-reference diffusion PROBLEM.json`).
#include <iostream>
#include <string_view>
#include <vector>

#include "brume/clouds/diffusion_reference.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  if (args.empty() || args[0] != "diffusion") {
    std::cerr << "usage: brume-clouds-reference diffusion PROBLEM.json [--threads N]\n";
    return 2;
  }
  return brume::clouds::run_diffusion_reference(std::span(args).subspan(1), std::cout, std::cerr);
}
