// ProbeModule: a test module with one parameter of every kind that records, in add_passes, the
// values the frame was built with, so tests see a --set value arrive in a frame.
#pragma once

#include <optional>
#include <string>

#include "brume/render/module_parameters.hpp"
#include "brume/render/render_module.hpp"

namespace brume::test {

struct ProbeObservation {
  std::uint64_t frame = 0;
  double gain = 0.0;
  int steps = 0;
  bool mirror = false;
  std::string mode;
  float medium_g = 0.0f;  // the FrameView's medium, as the module received it
};

class ProbeModule final : public render::RenderModule, public render::ParameterSet {
 public:
  [[nodiscard]] std::string_view name() const override { return "probe"; }
  Status init(render::ModuleContext&) override { return {}; }
  [[nodiscard]] render::StageMask stages() const override { return render::stage_bit(render::Stage::surfaces); }
  Status add_passes(graph::FrameGraph&, const render::FrameView& view, render::ModuleContext&, render::Stage) override {
    last = ProbeObservation{view.frame, gain_, steps_, mirror_, kModes[mode_], view.medium.medium.g};
    ++frames_seen;
    return {};
  }
  render::ParameterSet* parameters() override { return this; }

  [[nodiscard]] std::vector<render::ParameterInfo> parameter_infos() const override;
  [[nodiscard]] std::string parameter_value(std::string_view name) const override;
  Status set_parameter(std::string_view name, std::string_view value) override;

  std::optional<ProbeObservation> last;
  int frames_seen = 0;

 private:
  static constexpr const char* kModes[] = {"flat", "ramp", "wave"};
  double gain_ = 1.0;
  int steps_ = 8;
  bool mirror_ = false;
  int mode_ = 0;
};

}  // namespace brume::test
