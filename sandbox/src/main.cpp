// brume-sandbox: the game-style app; one clear message and a non-zero exit code on any user
// error: 2 for the command line (flags, --set names and values), 1 for the rest.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli_options.hpp"
#include "parameter_help.hpp"
#include "sandbox_app.hpp"
#include "sandbox_error.hpp"
#include "sandbox_parameters.hpp"
#include "scene_export.hpp"

namespace {

int fail(const brume::Error& e) {
  const bool usage = brume::sandbox::is_usage_error(e.code);
  std::fprintf(stderr, "brume-sandbox: %s%s\n", usage ? "" : "error: ", e.message.c_str());
  return usage ? 2 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace brume::sandbox;
  std::vector<std::string> args(argv + 1, argv + argc);
  auto options = parse_cli(args);
  if (!options) return fail(options.error());
  try {
    // The same catalogue a session builds, over stand-ins: --help lists it, and every --set is
    // checked against it before the scene and the device are loaded.
    auto detached = DetachedParameters::create(SandboxSettings{}.exposure);
    if (!detached) return fail(detached.error());
    if (options->help) {
      std::printf("%s", cli_usage(parameter_help((*detached)->catalog(), {"medium"}, "the scene's")).c_str());
      return 0;
    }
    if (auto s = (*detached)->catalog().apply(options->sets); !s) return fail(s.error());
    if (!options->export_file.empty()) {
      if (auto s = export_scene(options->scene, options->export_file, options->draco); !s) return fail(s.error());
      std::printf("brume-sandbox: wrote '%s' to %s%s\n", options->scene.c_str(), options->export_file.c_str(),
                  options->draco ? " (Draco)" : "");
      return 0;
    }
    if (auto s = run_sandbox(*options); !s) return fail(s.error());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "brume-sandbox: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
