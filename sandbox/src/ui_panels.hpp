// Dear ImGui panels of the sandbox: per-module parameters, per-pass timings, toggles and debug views.
#pragma once

#include <deque>
#include <string>

#include "sandbox_session.hpp"

namespace brume::sandbox {

struct UiState {
  bool free_fly = false;
  bool paused = false;
  bool show_graph = false;
  std::deque<float> frame_ms;  // recent frame times for the graph
  std::string renderer_name;
};

// Draws every panel; edits go straight into the registry's components (validated at extract).
void draw_panels(SandboxSession& session, UiState& ui, double fps);

}  // namespace brume::sandbox
