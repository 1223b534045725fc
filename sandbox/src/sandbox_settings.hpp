// SandboxSettings: the renderer-side switches the sandbox's panels and --set change, kept as
// plain data so the same parameter list can be built (for --help and checking --set) before
// any device or renderer exists; the session hands them to the renderer every frame.
#pragma once

#include <string>
#include <vector>

namespace brume::sandbox {

struct ModuleSwitch {
  std::string module;  // RenderModule::name()
  bool enabled = true;
};

struct SandboxSettings {
  float exposure = 8.0f;  // multiplier of scene radiance before tone mapping
  bool wireframe = false; // G-buffer drawn as lines (debug view)
  std::vector<ModuleSwitch> modules;
};

}  // namespace brume::sandbox
