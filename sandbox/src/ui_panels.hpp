// Dear ImGui panels of the sandbox: the parameter groups (view, medium, one per module, drawn
// from the catalogue), per-pass timings and the camera toggles.
#pragma once

#include <deque>
#include <map>
#include <string>

#include "sandbox_session.hpp"

namespace brume::sandbox {

struct UiState {
  bool free_fly = false;
  bool paused = false;
  bool show_graph = false;
  std::deque<float> frame_ms;  // recent frame times for the graph
  std::string renderer_name;
  std::map<std::string, std::string> parameter_errors;  // per group: the last rejected edit
};

// Draws every panel; parameter edits go through the session's catalogue.
void draw_panels(SandboxSession& session, UiState& ui, double fps);

}  // namespace brume::sandbox
