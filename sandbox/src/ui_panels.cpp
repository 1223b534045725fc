// The sandbox's panels. Parameter ranges are the components' valid ranges (g in (-1, 1), kt >= 0).
#include "ui_panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <vector>

#include "brume/airlight/airlight_module.hpp"
#include "brume/scene/participating_medium.hpp"

namespace brume::sandbox {
namespace {

void medium_panel(SandboxSession& s) {
  if (!ImGui::CollapsingHeader("Airlight (Hong et al.)", ImGuiTreeNodeFlags_DefaultOpen)) return;
  bool enabled = s.renderer().module_enabled("airlight");
  if (ImGui::Checkbox("enabled", &enabled)) s.renderer().set_module_enabled("airlight", enabled);
  if (auto* m = dynamic_cast<airlight::AirlightModule*>(s.renderer().module("airlight"))) {
    bool only = m->airlight_only();
    if (ImGui::Checkbox("airlight only (La, debug view)", &only)) m->set_airlight_only(only);
    bool march = m->desc().method == airlight::AirlightMethod::raymarch;
    int samples = m->desc().raymarch_samples;
    if (ImGui::Checkbox("ray-march reference", &march))
      m->set_method(march ? airlight::AirlightMethod::raymarch : airlight::AirlightMethod::analytic, samples);
    if (march && ImGui::SliderInt("samples per ray", &samples, 4, 1024, "%d", ImGuiSliderFlags_Logarithmic))
      m->set_method(airlight::AirlightMethod::raymarch, samples);
  }
  if (s.instance().media.empty()) {
    ImGui::TextUnformatted("this scene has no participating medium");
    return;
  }
  auto& m = s.registry().get<scene::ParticipatingMedium>(s.instance().media.front());
  float kt = m.extinction_per_m.x;
  if (ImGui::SliderFloat("kappa_t (1/m)", &kt, 0.0f, 0.5f, "%.4f", ImGuiSliderFlags_Logarithmic))
    m.extinction_per_m = glm::vec3(std::max(kt, 0.0f));
  // |g| < 1 is the HG model's range; the slider stops short of the poles on purpose.
  ImGui::SliderFloat("g (HG asymmetry)", &m.g, -0.95f, 0.95f, "%.3f");
  int mode = m.phase_mode == scene::PhaseMode::legendre ? 0 : 1;
  if (ImGui::Combo("phase", &mode, "legendre (g at run time)\0exact HG (tables per g)\0"))
    m.phase_mode = mode == 0 ? scene::PhaseMode::legendre : scene::PhaseMode::exact;
  if (m.phase_mode == scene::PhaseMode::legendre) ImGui::SliderInt("Legendre order N", &m.legendre_order, 0, 7);
}

void timings_panel(SandboxSession& s, UiState& ui, double fps) {
  if (!ImGui::CollapsingHeader("Timings", ImGuiTreeNodeFlags_DefaultOpen)) return;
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

void view_panel(SandboxSession& s, UiState& ui) {
  if (!ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::Checkbox("free-fly camera (Tab)", &ui.free_fly);
  ImGui::Checkbox("pause path (Space)", &ui.paused);
  float exposure = s.renderer().exposure();
  if (ImGui::SliderFloat("exposure", &exposure, 0.1f, 100.0f, "%.2f", ImGuiSliderFlags_Logarithmic))
    s.renderer().set_exposure(exposure);
  ImGui::Checkbox("frame graph (graphviz text)", &ui.show_graph);
  bool wire = s.renderer().wireframe();
  if (ImGui::Checkbox("wireframe", &wire)) s.renderer().set_wireframe(wire);
  ImGui::TextUnformatted("WASD/QE move, right mouse look, wheel speed, Shift faster");
}

}  // namespace

void draw_panels(SandboxSession& session, UiState& ui, double fps) {
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(340, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("Brume");
  view_panel(session, ui);
  medium_panel(session);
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
