// AirlightEvaluator: runs airlight_eval.comp over sample buffers on any RHI device (GL or null).
//
// The tables are uploaded as textures (render::create_float_table), the samples go in a storage
// buffer and one compute dispatch writes one float per sample. On GL the GLSL runs; on the null
// device its CPU twin does, evaluating the module's float table path (airlight_tabulated,
// surface_airlight_tabulated) over the same tables in host memory. Used by brume-reference
// (--path gl / --path null) and by tests/gl/airlight.
#pragma once

#include <glm/vec4.hpp>
#include <memory>
#include <span>
#include <vector>

#include "brume/airlight/airlight_pixel.hpp"
#include "brume/airlight/airlight_ray.hpp"
#include "brume/airlight/surface_radiance.hpp"
#include "brume/base/error.hpp"
#include "brume/rhi/device.hpp"

namespace brume::airlight {

struct SurfaceEvalSample {
  SurfaceSample surface;
  double kt = 0.0;
  double intensity = 1.0;
};

// Mirror of EvalBlock in airlight_eval.comp (std140).
struct AirlightEvalBlock {
  glm::ivec4 control;  // x: kind (0 La, 1 surface), y: sample count, z: 1 in exact mode
  glm::vec4 phase;     // x: g
  glm::vec4 w_lo;      // (2k+1) g^k, k = 0..3
  glm::vec4 w_hi;      // k = 4..7
};
static_assert(sizeof(AirlightEvalBlock) == 64, "AirlightEvalBlock must match std140 in airlight_eval.comp");

// The compute shader's CPU twin over `tables` (which it keeps alive).
[[nodiscard]] rhi::CpuKernel airlight_eval_kernel(std::shared_ptr<const AirlightTables> tables);

class AirlightEvaluator {
 public:
  // Creates the pipeline and uploads the tables that have texels. Errors name the step.
  [[nodiscard]] static Result<AirlightEvaluator> create(rhi::Device& device, const AirlightTables& tables);
  AirlightEvaluator(AirlightEvaluator&& o) noexcept;
  AirlightEvaluator& operator=(AirlightEvaluator&&) = delete;
  AirlightEvaluator(const AirlightEvaluator&) = delete;
  AirlightEvaluator& operator=(const AirlightEvaluator&) = delete;
  ~AirlightEvaluator();

  // La per ray (one dispatch), phase weights from the CPU as the deferred pass sets them.
  [[nodiscard]] Result<std::vector<float>> airlight(std::span<const AirlightRay> rays, const AirlightPhase& phase);
  // Lp = Lp,d + Lp,a per surface sample.
  [[nodiscard]] Result<std::vector<float>> surface(std::span<const SurfaceEvalSample> samples,
                                                   const AirlightPhase& phase);

 private:
  explicit AirlightEvaluator(rhi::Device& device) : device_(&device) {}
  Result<std::vector<float>> run(int kind, const std::vector<float>& packed, std::size_t count,
                                 const AirlightPhase& phase);
  void release();

  rhi::Device* device_ = nullptr;
  rhi::ShaderHandle shader_;
  rhi::PipelineHandle pipeline_;
  rhi::SamplerHandle sampler_;
  rhi::TextureHandle h_lo_, h_hi_, h_exact_;
  rhi::TextureHandle j_lo_, j_hi_, j_exact_;
  rhi::TextureHandle j_unused_;  // 1x1x1 zeros bound when no J table was given
};

}  // namespace brume::airlight
