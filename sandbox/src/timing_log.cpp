// report.json streaming, running means, and the stacked frame-time plot drawn with the figure kit's Canvas.
#include "timing_log.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "canvas.hpp"
#include "sandbox_error.hpp"

namespace brume::sandbox {
namespace {

// Distinguishable colours for up to 10 passes (then they repeat).
constexpr Rgba8 kPalette[] = {{230, 159, 0, 255},  {86, 180, 233, 255}, {0, 158, 115, 255},
                              {240, 228, 66, 255}, {0, 114, 178, 255},  {213, 94, 0, 255},
                              {204, 121, 167, 255}, {150, 150, 150, 255}, {120, 80, 200, 255},
                              {60, 200, 200, 255}};

double plotted_ms(const PassTiming& p) { return p.gpu_ms ? *p.gpu_ms : p.cpu_ms; }

double total_ms(const FrameTiming& f) {
  double t = 0.0;
  for (const auto& p : f.passes) t += plotted_ms(p);
  return t;
}

nlohmann::json frame_json(const FrameTiming& f) {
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
  return jf;
}

nlohmann::json bake_json(const BakeTiming& b) {
  nlohmann::json stages = nlohmann::json::object();
  for (const BakeStageTiming& st : b.stages) stages[st.name + "_ms"] = st.ms;
  nlohmann::json solves = nlohmann::json::array();
  for (const BakeSolveTiming& s : b.solves)
    solves.push_back({{"channel", s.channel},
                      {"cycles", s.cycles},
                      {"residual_history", s.residual_history},
                      {"clear_air_cycles", s.clear_air_cycles}});
  nlohmann::json jb{{"module", b.module},     {"started_frame", b.started_frame}, {"trigger", b.trigger},
                    {"grid", b.grid},         {"total_ms", b.total_ms},           {"stages", stages},
                    {"clear_air_iterations", b.clear_air_iterations},             {"border_voxels", b.border_voxels},
                    {"solves", solves}};
  jb["shown_frame"] = b.shown_frame ? nlohmann::json(*b.shown_frame) : nlohmann::json(nullptr);
  jb["error"] = b.error.empty() ? nlohmann::json(nullptr) : nlohmann::json(b.error);
  return jb;
}

}  // namespace

TimingLog::TimingLog(std::size_t skip_first, std::size_t max_plot_frames)
    : skip_first_(skip_first), max_plot_frames_(std::max<std::size_t>(max_plot_frames, 2)) {
  // One more than the cap: the series briefly holds it before thinning.
  plot_.reserve(max_plot_frames_ + 1);
}

TimingLog::~TimingLog() {
  if (!report_.is_open()) return;
  report_.close();
  std::error_code ec;
  std::filesystem::remove(report_path_ + ".tmp", ec);
}

Status TimingLog::open_report(const std::string& path, const CaptureInfo& info) {
  report_path_ = path;
  report_.open(path + ".tmp", std::ios::trunc);
  if (!report_) return make_error(SandboxErrc::io, "{}: cannot open {}.tmp for writing", path, path);
  // The same document nlohmann would write for the whole capture, with the frames one per line
  // so that they can be written as they become final.
  report_ << "{\n"
          << "  \"backend\": " << nlohmann::json(info.backend).dump() << ",\n"
          << "  \"dt_s\": " << nlohmann::json(info.dt).dump() << ",\n"
          << "  \"renderer\": " << nlohmann::json(info.renderer).dump() << ",\n"
          << "  \"resolution\": " << nlohmann::json({info.width, info.height}).dump() << ",\n"
          << "  \"scene\": " << nlohmann::json(info.scene).dump() << ",\n"
          << "  \"frames\": [";
  first_report_frame_ = true;
  if (!report_) return make_error(SandboxErrc::io, "{}: write failed", path);
  return {};
}

Status TimingLog::add(const FrameTiming& f) {
  if (report_.is_open()) {
    report_ << (first_report_frame_ ? "\n    " : ",\n    ") << frame_json(f).dump();
    first_report_frame_ = false;
    if (!report_) return make_error(SandboxErrc::io, "{}: write failed at frame {}", report_path_, f.index);
  }
  for (const auto& p : f.passes) {
    auto it = std::find_if(sums_.begin(), sums_.end(), [&](const PassSums& s) { return s.name == p.name; });
    if (it == sums_.end()) it = sums_.insert(sums_.end(), PassSums{p.name});
    if (frames_added_ < skip_first_) continue;
    it->cpu_ms += p.cpu_ms;
    ++it->n;
    if (p.gpu_ms) {
      it->gpu_ms += *p.gpu_ms;
      ++it->n_gpu;
    }
  }
  if (frames_added_ < skip_first_) early_.push_back(f);

  const double total = total_ms(f);
  max_total_all_ms_ = std::max(max_total_all_ms_, total);
  if (frames_added_ >= skip_first_) max_total_steady_ms_ = std::max(max_total_steady_ms_, total);
  if (f.index % plot_stride_ == 0) {
    plot_.push_back(PlotFrame{f.index, f.passes, total});
    if (plot_.size() > max_plot_frames_) {
      // Keep every other frame and double the stride: the series stays evenly spaced.
      plot_stride_ *= 2;
      std::erase_if(plot_, [&](const PlotFrame& p) { return p.index % plot_stride_ != 0; });
    }
  }
  ++frames_added_;
  return {};
}

Status TimingLog::close_report() {
  if (!report_.is_open()) return {};
  nlohmann::json summary = nlohmann::json::array();
  for (const auto& m : mean_per_pass()) {
    nlohmann::json jm{{"name", m.name}, {"mean_cpu_ms", m.cpu_ms}};
    jm["mean_gpu_ms"] = m.gpu_ms ? nlohmann::json(*m.gpu_ms) : nlohmann::json(nullptr);
    summary.push_back(jm);
  }
  nlohmann::json bakes = nlohmann::json::array();
  for (const BakeTiming& b : bakes_) bakes.push_back(bake_json(b));
  report_ << (first_report_frame_ ? "],\n" : "\n  ],\n") << "  \"bakes\": " << bakes.dump()
          << ",\n  \"mean_per_pass_after_2_frames\": " << summary.dump() << "\n}\n";
  report_.close();
  if (!report_) return make_error(SandboxErrc::io, "{}: write failed", report_path_);
  std::error_code ec;
  std::filesystem::rename(report_path_ + ".tmp", report_path_, ec);
  if (ec) return make_error(SandboxErrc::io, "{}: cannot move {}.tmp into place: {}", report_path_, report_path_, ec.message());
  return {};
}

std::vector<PassTiming> TimingLog::mean_per_pass() const {
  std::vector<PassTiming> out;
  // Too few frames to skip the first ones: the last frame stands for the mean.
  const FrameTiming* only = frames_added_ > 0 && frames_added_ <= skip_first_ ? &early_.back() : nullptr;
  for (const PassSums& s : sums_) {
    PassTiming m{s.name, 0.0, std::nullopt};
    if (only != nullptr) {
      for (const auto& p : only->passes) {
        if (p.name != s.name) continue;
        m.cpu_ms = p.cpu_ms;
        m.gpu_ms = p.gpu_ms;
      }
    } else {
      if (s.n) m.cpu_ms = s.cpu_ms / static_cast<double>(s.n);
      if (s.n_gpu) m.gpu_ms = s.gpu_ms / static_cast<double>(s.n_gpu);
    }
    out.push_back(m);
  }
  return out;
}

Status TimingLog::write_plot(const std::string& path, const CaptureInfo& info) const {
  constexpr int kW = 960, kH = 480, kLeft = 70, kRight = 220, kTop = 40, kBottom = 50;
  const Rgba8 bg{24, 26, 30, 255}, axis{200, 200, 200, 255}, grid{55, 58, 64, 255}, text{230, 230, 230, 255};
  Canvas c(kW, kH, bg);
  const int pw = kW - kLeft - kRight, ph = kH - kTop - kBottom;
  const std::size_t n = frames_added_;

  // Scaling the axis to the first frames would flatten the rest, so the axis covers the steady
  // frames and taller bars are clipped and marked.
  const double max_total = n > skip_first_ + 2 ? max_total_steady_ms_ : max_total_all_ms_;
  // Round the axis up to 1, 2 or 5 × 10^k so the tick labels are readable.
  double top = 1e-3;
  while (top < max_total) {
    for (double m : {2.0, 2.5, 2.0}) {
      top *= m;
      if (top >= max_total) break;
    }
  }
  const bool any_gpu = std::any_of(plot_.begin(), plot_.end(), [](const PlotFrame& f) {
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
  if (!plot_.empty()) {
    for (int x = 0; x < pw; ++x) {
      const std::size_t fi = std::min(n - 1, static_cast<std::size_t>(static_cast<double>(x) / pw * static_cast<double>(n)));
      const PlotFrame& f = plot_[std::min(plot_.size() - 1, fi / plot_stride_)];
      double acc = 0.0;
      for (std::size_t k = 0; k < sums_.size(); ++k) {
        double v = 0.0;
        for (const auto& p : f.passes)
          if (p.name == sums_[k].name) v += plotted_ms(p);
        const int y0 = kTop + ph - static_cast<int>(acc / top * ph);
        acc += v;
        const int y1 = kTop + ph - static_cast<int>(acc / top * ph);
        c.fill_rect(kLeft + x, std::max(y1, kTop), kLeft + x + 1, std::max(y0, kTop), kPalette[k % std::size(kPalette)]);
      }
      if (f.total_ms > top) c.fill_rect(kLeft + x, kTop - 4, kLeft + x + 1, kTop, Rgba8{255, 60, 60, 255});
    }
  }
  c.vline(kLeft, kTop, kTop + ph + 1, axis);
  c.hline(kLeft, kLeft + pw, kTop + ph, axis);
  c.draw_text(kLeft, kTop + ph + 10, "frame 0", axis);
  const std::string last = fmt::format("frame {}", n ? n - 1 : 0);
  c.draw_text(kLeft + pw - Canvas::text_width(last), kTop + ph + 10, last, axis);
  c.draw_text(kLeft + pw / 2 - 60, kTop + ph + 28, "along the camera path", axis);
  // Only frames before the steady range can exceed the axis, and those are kept whole.
  for (const FrameTiming& f : early_) {
    const double t = total_ms(f);
    if (t > top) {
      c.draw_text(kLeft + 8, kTop + 6, fmt::format("red marks: clipped (frame {} took {:.0f} ms)", f.index, t),
                  Rgba8{255, 90, 90, 255});
      break;
    }
  }
  const auto means = mean_per_pass();
  for (std::size_t k = 0; k < sums_.size(); ++k) {
    const int y = kTop + static_cast<int>(k) * 18;
    c.fill_rect(kLeft + pw + 14, y, kLeft + pw + 26, y + 10, kPalette[k % std::size(kPalette)]);
    const double mean = means[k].gpu_ms ? *means[k].gpu_ms : means[k].cpu_ms;
    c.draw_text(kLeft + pw + 32, y + 2, fmt::format("{} {:.2f}", sums_[k].name, mean), text);
  }
  return c.write_png(path);
}

}  // namespace brume::sandbox
