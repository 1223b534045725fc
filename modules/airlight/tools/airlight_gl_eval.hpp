// AirlightGlEvaluator: runs airlight_eval.comp over sample buffers with the tables as GL textures (the GL path).
//
// Needs a current OpenGL 4.5 core context on the calling thread. Used by brume-reference --path gl
// and tests/gl/airlight; the frame-graph pass reads the same textures with the same GLSL.
#pragma once

#include <span>
#include <vector>

#include "brume/airlight/airlight_pixel.hpp"
#include "brume/airlight/airlight_ray.hpp"
#include "brume/airlight/surface_radiance.hpp"
#include "brume/base/error.hpp"

namespace brume::airlight {

struct SurfaceEvalSample {
  SurfaceSample surface;
  double kt = 0.0;
  double intensity = 1.0;
};

class AirlightGlEvaluator {
 public:
  // Compiles the program and uploads the tables (only those with texels). Errors name the GL step.
  static Result<AirlightGlEvaluator> create(const AirlightTables& tables);
  AirlightGlEvaluator(AirlightGlEvaluator&& o) noexcept;
  AirlightGlEvaluator& operator=(AirlightGlEvaluator&&) = delete;
  AirlightGlEvaluator(const AirlightGlEvaluator&) = delete;
  AirlightGlEvaluator& operator=(const AirlightGlEvaluator&) = delete;
  ~AirlightGlEvaluator();

  // La per ray (one dispatch), phase weights from the CPU as the deferred pass will set them.
  [[nodiscard]] std::vector<float> airlight(std::span<const AirlightRay> rays, const AirlightPhase& phase);
  // Lp = Lp,d + Lp,a per surface sample.
  [[nodiscard]] std::vector<float> surface(std::span<const SurfaceEvalSample> samples, const AirlightPhase& phase);

 private:
  AirlightGlEvaluator() = default;
  std::vector<float> run(int kind, const std::vector<float>& packed, std::size_t count, const AirlightPhase& phase);
  unsigned program_ = 0;
  unsigned h_lo_ = 0, h_hi_ = 0, h_exact_ = 0;
  unsigned j_lo_ = 0, j_hi_ = 0, j_exact_ = 0;
};

}  // namespace brume::airlight
