// brume-sandbox: the game-style app; one clear message and a non-zero exit code on any user error.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli_options.hpp"
#include "sandbox_app.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  auto options = brume::sandbox::parse_cli(args);
  if (!options) {
    std::fprintf(stderr, "brume-sandbox: %s\n", options.error().message.c_str());
    return 2;
  }
  if (options->help) {
    std::printf("%s", brume::sandbox::cli_usage().c_str());
    return 0;
  }
  try {
    if (auto s = brume::sandbox::run_sandbox(*options); !s) {
      std::fprintf(stderr, "brume-sandbox: error: %s\n", s.error().message.c_str());
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "brume-sandbox: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
