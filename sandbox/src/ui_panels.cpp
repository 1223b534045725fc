// The sandbox's panels. Parameter widgets come from the catalogue's ParameterInfo, so a module's
// panel appears by implementing RenderModule::parameters().
#include "ui_panels.hpp"

#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <vector>

#include "brume/clouds/clouds_module.hpp"
#include "parameter_panel.hpp"

namespace brume::sandbox {
namespace {

// The bake runs on the job system while the old one stays drawn: its progress, else the last one's cost.
void cloud_bake_status(SandboxSession& s) {
  const auto* clouds = dynamic_cast<const clouds::CloudsModule*>(s.renderer().module("clouds"));
  if (clouds == nullptr) return;
  const clouds::CloudsBakeState st = clouds->bake_state();
  if (st.baking) {
    const std::string label = fmt::format("baking: {} {:.0f}%", st.stage, 100.0 * st.fraction);
    ImGui::ProgressBar(static_cast<float>(st.fraction), ImVec2(-1.0f, 0.0f), label.c_str());
    if (st.have_bake) ImGui::TextUnformatted("showing the previous bake until this one is ready");
  } else if (st.have_bake) {
    const clouds::CloudsBakeReport& r = st.last;
    ImGui::Text("bake %llu: %ux%ux%u in %.0f ms (incident %.0f, solve %.0f, clear air %.0f)",
                static_cast<unsigned long long>(st.bakes_done), r.size[0], r.size[1], r.size[2], r.total_ms,
                r.incident_ms, r.solve_ms, r.clear_air_ms);
  }
  if (!st.last_error.empty()) ImGui::TextWrapped("last bake failed: %s", st.last_error.c_str());
}

void parameter_panels(SandboxSession& s, UiState& ui) {
  for (const ParameterGroup& g : s.parameters().groups()) {
    if (!ImGui::CollapsingHeader(g.title.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) continue;
    if (g.title == "medium" && s.medium() == nullptr) {
      ImGui::TextUnformatted("this scene has no participating medium");
      continue;
    }
    std::string& error = ui.parameter_errors[g.title];
    for (render::ParameterSet* set : g.sets) draw_parameter_set(*set, error);
    if (g.title == "clouds") cloud_bake_status(s);
  }
}

void timings_panel(SandboxSession& s, UiState& ui, double fps) {
  if (!ImGui::CollapsingHeader("timings", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::Text("%.1f fps, %ux%u, %s", fps, s.renderer().width(), s.renderer().height(), ui.renderer_name.c_str());
  std::vector<float> hist(ui.frame_ms.begin(), ui.frame_ms.end());
  if (!hist.empty()) {
    const float top = *std::max_element(hist.begin(), hist.end());
    ImGui::PlotLines("frame ms", hist.data(), static_cast<int>(hist.size()), 0, nullptr, 0.0f, top * 1.1f,
                     ImVec2(0, 60));
  }
  // GPU times arrive a few frames late: show the newest frame that has them.
  const std::uint64_t last = s.renderer().graph().frame();
  const graph::FrameTimings* t = nullptr;
  for (std::uint64_t f = last; f + graph::FrameGraph::kTimingFrames > last && f > 0; --f) {
    t = s.renderer().timings(f);
    if (t != nullptr && t->gpu_complete) break;
  }
  if (t == nullptr) return;
  if (ImGui::BeginTable("passes", 3, ImGuiTableFlags_RowBg)) {
    ImGui::TableSetupColumn("pass", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("cpu ms", ImGuiTableColumnFlags_WidthFixed, 60.0f);
    ImGui::TableSetupColumn("gpu ms", ImGuiTableColumnFlags_WidthFixed, 70.0f);
    ImGui::TableHeadersRow();
    for (const auto& p : t->passes) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(p.name.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", p.cpu_ms);
      ImGui::TableNextColumn();
      if (p.gpu_ms) ImGui::Text("%.3f", *p.gpu_ms);
      else ImGui::TextUnformatted("-");
    }
    ImGui::EndTable();
  }
}

void camera_panel(UiState& ui) {
  if (!ImGui::CollapsingHeader("camera", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::Checkbox("free-fly camera (Tab)", &ui.free_fly);
  ImGui::Checkbox("pause path (Space)", &ui.paused);
  ImGui::Checkbox("frame graph (graphviz text)", &ui.show_graph);
  ImGui::TextUnformatted("WASD/QE move, right mouse look, wheel speed, Shift faster");
}

}  // namespace

void draw_panels(SandboxSession& session, UiState& ui, double fps) {
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(340, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("Brume");
  camera_panel(ui);
  parameter_panels(session, ui);
  timings_panel(session, ui, fps);
  ImGui::End();
  if (ui.show_graph) {
    ImGui::SetNextWindowSize(ImVec2(520, 400), ImGuiCond_FirstUseEver);
    ImGui::Begin("Frame graph", &ui.show_graph);
    const std::string dot = session.renderer().graph().to_dot();
    ImGui::TextUnformatted(dot.c_str());
    ImGui::End();
  }
}

}  // namespace brume::sandbox
