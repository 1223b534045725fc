// AirlightEvaluator over the RHI: table textures (node-centred, linear, clamp), one compute dispatch, readback; and the CPU twin.
#include "airlight_eval.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

#include "brume/airlight/airlight_params.hpp"
#include "brume/airlight/airlight_shader_sources.hpp"
#include "brume/airlight/airlight_tabulated.hpp"
#include "brume/render/texture_upload.hpp"
#include "brume/rhi/command_list.hpp"

namespace brume::airlight {
namespace {

constexpr std::uint32_t kGroupSize = 64;  // local_size_x of airlight_eval.comp
constexpr std::uint32_t kFloatsPerSample = 8;

// The Legendre order the weights encode (w_k = 0 above it; for g = 0 the order is irrelevant).
int order_of(const AirlightEvalBlock& b) {
  const float w[8] = {b.w_lo.x, b.w_lo.y, b.w_lo.z, b.w_lo.w, b.w_hi.x, b.w_hi.y, b.w_hi.z, b.w_hi.w};
  int order = 0;
  for (int k = 0; k < 8; ++k)
    if (w[k] != 0.0f) order = k;
  return order;
}

Result<rhi::TextureHandle> upload_h(rhi::Device& d, std::string_view name, const HTable& t, int first) {
  return render::create_float_table(d,
                                    {.name = name,
                                     .width = static_cast<std::uint32_t>(t.size_a),
                                     .height = static_cast<std::uint32_t>(t.size_b),
                                     .channels = t.channels,
                                     .first_channel = first},
                                    t.texels);
}
Result<rhi::TextureHandle> upload_j(rhi::Device& d, std::string_view name, const JTable& t, int first) {
  return render::create_float_table(d,
                                    {.name = name,
                                     .type = rhi::TextureType::tex3d,
                                     .width = static_cast<std::uint32_t>(t.size_a),
                                     .height = static_cast<std::uint32_t>(t.size_b),
                                     .depth = static_cast<std::uint32_t>(t.layers),
                                     .channels = t.channels,
                                     .first_channel = first},
                                    t.texels);
}

}  // namespace

rhi::CpuKernel airlight_eval_kernel(std::shared_ptr<const AirlightTables> tables) {
  return [tables = std::move(tables)](const rhi::KernelContext& k, std::uint32_t begin, std::uint32_t end) {
    const auto block = k.bindings.uniform<AirlightEvalBlock>(0);
    const auto samples = k.bindings.storage<float>(0);
    const auto results = k.bindings.storage<float>(1);
    const bool exact = block.control.z != 0;
    const AirlightPhase phase{exact ? PhaseMode::kExact : PhaseMode::kLegendre, block.phase.x, order_of(block)};
    const auto count = static_cast<std::uint32_t>(block.control.y);
    for (std::uint32_t i = begin; i < end && i < count; ++i) {
      const float* s = &samples[std::size_t{i} * kFloatsPerSample];
      float v = 0.0f;
      if (block.control.x == 0) {
        const AirlightRay ray{s[0], s[1], s[2], s[3] < 0.0f ? std::numeric_limits<double>::infinity() : s[3], s[4]};
        v = airlight_tabulated(ray, phase, exact ? tables->h_exact : tables->h_legendre);
      } else {
        const SurfaceSample surf{s[0], s[1], s[2], s[5], s[6], s[7]};
        v = surface_airlight_tabulated(surf, s[3], s[4], phase, exact ? tables->j_exact : tables->j_legendre) +
            static_cast<float>(surface_direct(surf, s[3], s[4]));
      }
      results[i] = v;
    }
  };
}

Result<AirlightEvaluator> AirlightEvaluator::create(rhi::Device& device, const AirlightTables& tables) {
  AirlightEvaluator e(device);
  auto shared = std::make_shared<const AirlightTables>(tables);
  auto sh = device.create_shader({.name = "airlight-eval",
                                  .compute = {airlight_eval_compute_source(), {}},
                                  .cpu_kernel = airlight_eval_kernel(shared)});
  if (!sh) return sh.error().with_context("airlight_eval.comp");
  e.shader_ = *sh;
  auto p = device.create_compute_pipeline({.name = "airlight-eval", .shader = e.shader_});
  if (!p) return p.error().with_context("airlight_eval.comp pipeline");
  e.pipeline_ = *p;
  auto s = device.create_sampler({.name = "airlight-eval-linear-clamp"});
  BRUME_TRY(s);
  e.sampler_ = *s;
  const auto put = [](rhi::TextureHandle& slot, Result<rhi::TextureHandle> t) -> Status {
    BRUME_TRY(t);
    slot = *t;
    return {};
  };
  if (!tables.h_legendre.texels.empty()) {
    BRUME_TRY(put(e.h_lo_, upload_h(device, "airlight-h-lo", tables.h_legendre, 0)));
    BRUME_TRY(put(e.h_hi_, upload_h(device, "airlight-h-hi", tables.h_legendre, 4)));
  }
  if (!tables.h_exact.texels.empty()) BRUME_TRY(put(e.h_exact_, upload_h(device, "airlight-h-exact", tables.h_exact, 0)));
  if (!tables.j_legendre.texels.empty()) {
    BRUME_TRY(put(e.j_lo_, upload_j(device, "airlight-j-lo", tables.j_legendre, 0)));
    BRUME_TRY(put(e.j_hi_, upload_j(device, "airlight-j-hi", tables.j_legendre, 4)));
  }
  if (!tables.j_exact.texels.empty()) BRUME_TRY(put(e.j_exact_, upload_j(device, "airlight-j-exact", tables.j_exact, 0)));
  // La-only evaluations carry no J table; the shader's 3-D samplers still need a texture bound.
  if (!e.j_lo_.valid() && !e.j_exact_.valid()) {
    const float zero[4] = {};
    BRUME_TRY(put(e.j_unused_, render::create_float_table(device,
                                                          {.name = "airlight-j-unused",
                                                           .type = rhi::TextureType::tex3d,
                                                           .width = 1,
                                                           .height = 1,
                                                           .depth = 1},
                                                          zero)));
  }
  return e;
}

AirlightEvaluator::AirlightEvaluator(AirlightEvaluator&& o) noexcept
    : device_(std::exchange(o.device_, nullptr)),
      shader_(std::exchange(o.shader_, {})),
      pipeline_(std::exchange(o.pipeline_, {})),
      sampler_(std::exchange(o.sampler_, {})),
      h_lo_(std::exchange(o.h_lo_, {})),
      h_hi_(std::exchange(o.h_hi_, {})),
      h_exact_(std::exchange(o.h_exact_, {})),
      j_lo_(std::exchange(o.j_lo_, {})),
      j_hi_(std::exchange(o.j_hi_, {})),
      j_exact_(std::exchange(o.j_exact_, {})),
      j_unused_(std::exchange(o.j_unused_, {})) {}

AirlightEvaluator::~AirlightEvaluator() { release(); }

void AirlightEvaluator::release() {
  if (device_ == nullptr) return;
  for (auto t : {h_lo_, h_hi_, h_exact_, j_lo_, j_hi_, j_exact_, j_unused_})
    if (t.valid()) (void)device_->destroy(t);
  if (sampler_.valid()) (void)device_->destroy(sampler_);
  if (pipeline_.valid()) (void)device_->destroy(pipeline_);
  if (shader_.valid()) (void)device_->destroy(shader_);
  device_ = nullptr;
}

Result<std::vector<float>> AirlightEvaluator::run(int kind, const std::vector<float>& packed, std::size_t count,
                                                  const AirlightPhase& phase) {
  std::vector<float> out(count, 0.0f);
  if (count == 0) return out;
  if (count > std::size_t{std::numeric_limits<std::int32_t>::max()})
    return make_error(AirlightErrc::gl_eval, "airlight eval: {} samples, at most {} in one dispatch", count,
                      std::numeric_limits<std::int32_t>::max());
  const bool exact = phase.mode == PhaseMode::kExact;
  const rhi::TextureHandle h_lo = exact ? h_exact_ : h_lo_, h_hi = exact ? h_exact_ : h_hi_;
  // The samplers of the unused kind still need a texture of their type: the other kind's tables.
  rhi::TextureHandle j_lo = exact ? j_exact_ : j_lo_, j_hi = exact ? j_exact_ : j_hi_;
  if (!h_lo.valid()) return make_error(AirlightErrc::gl_eval, "airlight eval: no {} H table was uploaded", exact ? "exact" : "Legendre");
  if (kind == 1 && !j_lo.valid()) return make_error(AirlightErrc::gl_eval, "airlight eval: no {} J table was uploaded", exact ? "exact" : "Legendre");
  if (!j_lo.valid()) j_lo = j_hi = j_exact_.valid() ? j_exact_ : j_lo_.valid() ? j_lo_ : j_unused_;

  auto in = device_->create_buffer({.name = "airlight-eval-samples",
                                    .size = packed.size() * sizeof(float),
                                    .usage = rhi::BufferUsage::storage,
                                    .initial_data = std::as_bytes(std::span(packed))});
  BRUME_TRY(in);
  auto res = device_->create_buffer(
      {.name = "airlight-eval-results", .size = count * sizeof(float), .usage = rhi::BufferUsage::storage});
  if (!res) {
    (void)device_->destroy(*in);
    return res.error();
  }
  const PhaseWeights pw = phase_weights(phase);
  const AirlightEvalBlock block{glm::ivec4(kind, static_cast<int>(count), exact ? 1 : 0, 0),
                                glm::vec4(static_cast<float>(phase.g), 0, 0, 0),
                                glm::vec4(pw.w[0], pw.w[1], pw.w[2], pw.w[3]),
                                glm::vec4(pw.w[4], pw.w[5], pw.w[6], pw.w[7])};
  rhi::CommandList cl("airlight-eval");
  cl.bind_pipeline(pipeline_);
  cl.bind_storage_buffer(0, *in, 0, 0, rhi::StorageAccess::read_only);
  cl.bind_storage_buffer(1, *res, 0, 0, rhi::StorageAccess::write_only);
  cl.bind_texture(0, h_lo, sampler_);
  cl.bind_texture(1, h_hi, sampler_);
  cl.bind_texture(2, j_lo, sampler_);
  cl.bind_texture(3, j_hi, sampler_);
  cl.push_uniforms(0, block);
  cl.dispatch(static_cast<std::uint32_t>((count + kGroupSize - 1) / kGroupSize));
  cl.barrier(rhi::BarrierFlags::transfer);
  Status st = device_->submit(cl);
  Result<std::vector<std::byte>> bytes = st ? device_->read_buffer(*res) : Result<std::vector<std::byte>>(st.error());
  (void)device_->destroy(*in);
  (void)device_->destroy(*res);
  BRUME_TRY(bytes);
  std::memcpy(out.data(), bytes->data(), count * sizeof(float));
  return out;
}

Result<std::vector<float>> AirlightEvaluator::airlight(std::span<const AirlightRay> rays, const AirlightPhase& phase) {
  std::vector<float> packed;
  packed.reserve(rays.size() * kFloatsPerSample);
  for (const auto& r : rays) {
    // Past float range a finite length is the same ray as an infinite one.
    const bool inf = std::isinf(r.length) || r.length > static_cast<double>(std::numeric_limits<float>::max());
    const float len = inf ? -1.0f : static_cast<float>(r.length);
    for (float v : {static_cast<float>(r.dsv), static_cast<float>(r.gamma), static_cast<float>(r.kt), len,
                    static_cast<float>(r.intensity), 0.0f, 0.0f, 0.0f})
      packed.push_back(v);
  }
  return run(0, packed, rays.size(), phase);
}

Result<std::vector<float>> AirlightEvaluator::surface(std::span<const SurfaceEvalSample> samples,
                                                      const AirlightPhase& phase) {
  std::vector<float> packed;
  packed.reserve(samples.size() * kFloatsPerSample);
  for (const auto& s : samples)
    for (double v : {s.surface.dsp, s.surface.cos_theta_s, s.surface.cos_theta_r, s.kt, s.intensity, s.surface.kd,
                     s.surface.ks, s.surface.n})
      packed.push_back(static_cast<float>(v));
  return run(1, packed, samples.size(), phase);
}

}  // namespace brume::airlight
