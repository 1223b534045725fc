// What every GL benchmark opens first: a headless GL 4.5 context and a device on it, kept for the
// whole process (the context must outlive every benchmark), and the GPU time of a frame's passes.
#pragma once

#include <memory>
#include <optional>
#include <string_view>

#include "brume/base/error.hpp"
#include "brume/render/renderer.hpp"
#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/gl/headless_context.hpp"

namespace brume::bench {

struct GlBenchDevice {
  std::unique_ptr<gl::HeadlessContext> ctx;
  std::unique_ptr<rhi::Device> device;
};

// No KHR_debug output: its per-call checks would be timed with the passes.
inline Result<GlBenchDevice> create_gl_bench_device() {
  GlBenchDevice out;
  auto c = gl::HeadlessContext::create({.debug = false});
  BRUME_TRY(c);
  out.ctx = std::move(c).value();
  auto d = rhi::create_gl_device({});
  BRUME_TRY(d);
  out.device = std::move(d).value();
  return out;
}

// The summed GPU ms of the passes named `prefix...` in the frame two before the renderer's last
// (timer queries arrive late); nullopt until that frame's times are in, or when fewer than
// `expected` such passes had a time.
inline std::optional<double> prefixed_gpu_ms(const render::Renderer& renderer, std::string_view prefix, int expected) {
  const graph::FrameTimings* t = renderer.timings(renderer.graph().frame() - 2);
  if (t == nullptr) return std::nullopt;
  double sum = 0.0;
  int n = 0;
  for (const auto& p : t->passes)
    if (p.name.rfind(prefix, 0) == 0 && p.gpu_ms) {
      sum += *p.gpu_ms;
      ++n;
    }
  if (n < expected) return std::nullopt;
  return sum;
}

}  // namespace brume::bench
