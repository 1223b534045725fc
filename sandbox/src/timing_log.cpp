// report.json writing and the stacked frame-time plot, drawn with the sandbox's own Canvas.
#include "timing_log.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "canvas.hpp"

namespace brume::sandbox {
namespace {

// Distinguishable colours for up to 10 passes (then they repeat).
constexpr Rgba8 kPalette[] = {{230, 159, 0, 255},  {86, 180, 233, 255}, {0, 158, 115, 255},
                              {240, 228, 66, 255}, {0, 114, 178, 255},  {213, 94, 0, 255},
                              {204, 121, 167, 255}, {150, 150, 150, 255}, {120, 80, 200, 255},
                              {60, 200, 200, 255}};

double plotted_ms(const PassTiming& p) { return p.gpu_ms ? *p.gpu_ms : p.cpu_ms; }

std::vector<std::string> pass_names(const std::vector<FrameTiming>& frames) {
  std::vector<std::string> names;
  for (const auto& f : frames)
    for (const auto& p : f.passes)
      if (std::find(names.begin(), names.end(), p.name) == names.end()) names.push_back(p.name);
  return names;
}

}  // namespace

std::vector<PassTiming> TimingLog::mean_per_pass(std::size_t skip_first) const {
  std::vector<PassTiming> out;
  for (const auto& name : pass_names(frames_)) {
    PassTiming m{name, 0.0, std::nullopt};
    double gpu = 0.0;
    std::size_t n = 0, ngpu = 0;
    for (std::size_t i = std::min(skip_first, frames_.size() > 1 ? frames_.size() - 1 : 0); i < frames_.size(); ++i) {
      for (const auto& p : frames_[i].passes) {
        if (p.name != name) continue;
        m.cpu_ms += p.cpu_ms;
        ++n;
        if (p.gpu_ms) {
          gpu += *p.gpu_ms;
          ++ngpu;
        }
      }
    }
    if (n) m.cpu_ms /= static_cast<double>(n);
    if (ngpu) m.gpu_ms = gpu / static_cast<double>(ngpu);
    out.push_back(m);
  }
  return out;
}

Status TimingLog::write_report(const std::string& path, const CaptureInfo& info) const {
  nlohmann::json j;
  j["scene"] = info.scene;
  j["backend"] = info.backend;
  j["renderer"] = info.renderer;
  j["resolution"] = {info.width, info.height};
  j["dt_s"] = info.dt;
  nlohmann::json frames = nlohmann::json::array();
  for (const auto& f : frames_) {
    nlohmann::json jf;
    jf["index"] = f.index;
    jf["time_s"] = f.time_s;
    jf["frame_cpu_ms"] = f.frame_cpu_ms;
    if (f.trace_hash) jf["trace_hash"] = *f.trace_hash;
    nlohmann::json passes = nlohmann::json::array();
    for (const auto& p : f.passes) {
      nlohmann::json jp{{"name", p.name}, {"cpu_ms", p.cpu_ms}};
      jp["gpu_ms"] = p.gpu_ms ? nlohmann::json(*p.gpu_ms) : nlohmann::json(nullptr);
      passes.push_back(jp);
    }
    jf["passes"] = passes;
    frames.push_back(jf);
  }
  j["frames"] = frames;
  nlohmann::json summary = nlohmann::json::array();
  for (const auto& m : mean_per_pass(2)) {
    nlohmann::json jm{{"name", m.name}, {"mean_cpu_ms", m.cpu_ms}};
    jm["mean_gpu_ms"] = m.gpu_ms ? nlohmann::json(*m.gpu_ms) : nlohmann::json(nullptr);
    summary.push_back(jm);
  }
  j["mean_per_pass_after_2_frames"] = summary;
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) return make_error("{}: cannot open for writing", path);
    out << j.dump(2) << "\n";
    if (!out) return make_error("{}: write failed", path);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return make_error("{}: cannot move {} into place: {}", path, tmp, ec.message());
  return {};
}

Status TimingLog::write_plot(const std::string& path, const CaptureInfo& info) const {
  constexpr int kW = 960, kH = 480, kLeft = 70, kRight = 220, kTop = 40, kBottom = 50;
  const Rgba8 bg{24, 26, 30, 255}, axis{200, 200, 200, 255}, grid{55, 58, 64, 255}, text{230, 230, 230, 255};
  Canvas c(kW, kH, bg);
  const auto names = pass_names(frames_);
  const int pw = kW - kLeft - kRight, ph = kH - kTop - kBottom;

  // The first frames pay for shader compiles and table uploads; scaling the axis to them would
  // flatten the rest, so the axis covers the steady frames and taller bars are clipped and marked.
  std::vector<double> totals;
  for (const auto& f : frames_) {
    double t = 0.0;
    for (const auto& p : f.passes) t += plotted_ms(p);
    totals.push_back(t);
  }
  double max_total = 0.0;
  for (std::size_t i = totals.size() > 4 ? 2 : 0; i < totals.size(); ++i) max_total = std::max(max_total, totals[i]);
  // Round the axis up to 1, 2 or 5 × 10^k so the tick labels are readable.
  double top = 1e-3;
  while (top < max_total) {
    for (double m : {2.0, 2.5, 2.0}) {
      top *= m;
      if (top >= max_total) break;
    }
  }
  const bool any_gpu = std::any_of(frames_.begin(), frames_.end(), [](const FrameTiming& f) {
    return std::any_of(f.passes.begin(), f.passes.end(), [](const PassTiming& p) { return p.gpu_ms.has_value(); });
  });
  c.draw_text(kLeft, 12, fmt::format("{} / {} / {}x{} - {} time per pass (ms), stacked", info.scene,
                                     info.backend, info.width, info.height, any_gpu ? "gpu" : "cpu"),
              text, 2);
  for (int i = 0; i <= 4; ++i) {
    const int y = kTop + ph - ph * i / 4;
    c.hline(kLeft, kLeft + pw, y, grid);
    const std::string label = fmt::format("{:.2f}", top * i / 4.0);
    c.draw_text(kLeft - 6 - Canvas::text_width(label), y - 3, label, axis);
  }
  const std::size_t n = frames_.size();
  if (n > 0) {
    for (int x = 0; x < pw; ++x) {
      const std::size_t fi = std::min(n - 1, static_cast<std::size_t>(static_cast<double>(x) / pw * static_cast<double>(n)));
      double acc = 0.0;
      for (std::size_t k = 0; k < names.size(); ++k) {
        double v = 0.0;
        for (const auto& p : frames_[fi].passes)
          if (p.name == names[k]) v += plotted_ms(p);
        const int y0 = kTop + ph - static_cast<int>(acc / top * ph);
        acc += v;
        const int y1 = kTop + ph - static_cast<int>(acc / top * ph);
        c.fill_rect(kLeft + x, std::max(y1, kTop), kLeft + x + 1, std::max(y0, kTop), kPalette[k % std::size(kPalette)]);
      }
      if (totals[fi] > top) c.fill_rect(kLeft + x, kTop - 4, kLeft + x + 1, kTop, Rgba8{255, 60, 60, 255});
    }
  }
  c.vline(kLeft, kTop, kTop + ph + 1, axis);
  c.hline(kLeft, kLeft + pw, kTop + ph, axis);
  c.draw_text(kLeft, kTop + ph + 10, "frame 0", axis);
  const std::string last = fmt::format("frame {}", n ? n - 1 : 0);
  c.draw_text(kLeft + pw - Canvas::text_width(last), kTop + ph + 10, last, axis);
  c.draw_text(kLeft + pw / 2 - 60, kTop + ph + 28, "along the camera path", axis);
  for (std::size_t i = 0; i < totals.size(); ++i) {
    if (totals[i] > top) {
      c.draw_text(kLeft + 8, kTop + 6, fmt::format("red marks: clipped (frame {} took {:.0f} ms)", i, totals[i]),
                  Rgba8{255, 90, 90, 255});
      break;
    }
  }
  const auto means = mean_per_pass(2);
  for (std::size_t k = 0; k < names.size(); ++k) {
    const int y = kTop + static_cast<int>(k) * 18;
    c.fill_rect(kLeft + pw + 14, y, kLeft + pw + 26, y + 10, kPalette[k % std::size(kPalette)]);
    const double mean = means[k].gpu_ms ? *means[k].gpu_ms : means[k].cpu_ms;
    c.draw_text(kLeft + pw + 32, y + 2, fmt::format("{} {:.2f}", names[k], mean), text);
  }
  return c.write_png(path);
}

}  // namespace brume::sandbox
