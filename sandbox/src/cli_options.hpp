// The sandbox's command line: what to render, how, where the capture goes, and --set values.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "brume/base/error.hpp"
#include "parameter_catalog.hpp"

namespace brume::sandbox {

enum class BackendKind { gl, null };

struct CliOptions {
  std::string scene = "village";       // a procedural scene's name, or a .gltf/.glb path
  BackendKind backend = BackendKind::gl;
  bool headless = false;               // forced; also chosen when there is no display
  bool info = false;                   // print the scene summary as JSON and exit
  std::optional<std::uint32_t> frames; // stop after N frames (capture mode when --out is set)
  std::string out_dir;                 // capture directory (frames, report.json, frame_times.png)
  std::uint32_t width = 640;
  std::uint32_t height = 360;
  double dt = 1.0 / 30.0;              // fixed time step along the camera path, seconds
  std::string camera_path;             // JSON file; empty = the scene's default path
  std::uint32_t threads = 2;           // worker threads of the job system
  std::uint32_t max_shadow_resolution = 4096;  // caps every shadow map (power of two, 64..4096)
  // --set NAME=VALUE in command-line order (--exposure X is view.exposure=X); checked against
  // the parameter catalogue after parsing, applied once the scene is loaded.
  std::vector<ParameterAssignment> sets;
  std::string export_file;             // write the scene as .glb and exit
  bool draco = false;                  // --export with KHR_draco_mesh_compression
  bool help = false;
};

// Parses argv; an unknown flag or a bad value gives an Error naming it (code SandboxErrc::usage).
Result<CliOptions> parse_cli(const std::vector<std::string>& args);
// The flags, then `parameters` (the --set list, from parameter_help()).
std::string cli_usage(const std::string& parameters);

}  // namespace brume::sandbox
