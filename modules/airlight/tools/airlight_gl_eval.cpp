// GL side of the airlight evaluation: table textures (node-centred, GL_LINEAR, clamp) and one compute dispatch.
#include "airlight_gl_eval.hpp"

#include <glad/gl.h>

#include <cmath>
#include <string>

#include "brume/airlight/airlight_shader_sources.hpp"
#include "brume/airlight/airlight_tabulated.hpp"

namespace brume::airlight {

namespace {

// Splits interleaved channels [first, first + n) of `src` (channels per texel) into a packed array.
std::vector<float> channels_of(const std::vector<float>& src, int channels, int first, int n) {
  const std::size_t texels = src.size() / static_cast<std::size_t>(channels);
  std::vector<float> out(texels * static_cast<std::size_t>(n), 0.0f);
  for (std::size_t t = 0; t < texels; ++t)
    for (int c = 0; c < n && first + c < channels; ++c)
      out[t * static_cast<std::size_t>(n) + static_cast<std::size_t>(c)] =
          src[t * static_cast<std::size_t>(channels) + static_cast<std::size_t>(first + c)];
  return out;
}

void set_sampling(GLuint tex) {
  glTextureParameteri(tex, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(tex, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(tex, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(tex, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTextureParameteri(tex, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
}

GLuint texture_2d(const HTable& t, int first, int n) {
  if (t.texels.empty()) return 0;
  const auto data = channels_of(t.texels, t.channels, first, n);
  GLuint tex = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &tex);
  glTextureStorage2D(tex, 1, n == 4 ? GL_RGBA32F : GL_RG32F, t.size_a, t.size_b);
  glTextureSubImage2D(tex, 0, 0, 0, t.size_a, t.size_b, n == 4 ? GL_RGBA : GL_RG, GL_FLOAT, data.data());
  set_sampling(tex);
  return tex;
}

GLuint texture_3d(const JTable& t, int first, int n) {
  if (t.texels.empty()) return 0;
  const auto data = channels_of(t.texels, t.channels, first, n);
  GLuint tex = 0;
  glCreateTextures(GL_TEXTURE_3D, 1, &tex);
  glTextureStorage3D(tex, 1, n == 4 ? GL_RGBA32F : GL_R32F, t.size_a, t.size_b, t.layers);
  glTextureSubImage3D(tex, 0, 0, 0, 0, t.size_a, t.size_b, t.layers, n == 4 ? GL_RGBA : GL_RED, GL_FLOAT,
                      data.data());
  set_sampling(tex);
  return tex;
}

}  // namespace

Result<AirlightGlEvaluator> AirlightGlEvaluator::create(const AirlightTables& tables) {
  const std::string src(airlight_eval_compute_source());
  const char* p = src.c_str();
  const GLuint sh = glCreateShader(GL_COMPUTE_SHADER);
  glShaderSource(sh, 1, &p, nullptr);
  glCompileShader(sh);
  GLint ok = 0;
  glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::string log(4096, '\0');
    glGetShaderInfoLog(sh, static_cast<GLsizei>(log.size()), nullptr, log.data());
    glDeleteShader(sh);
    return make_error("airlight_eval.comp: compile failed: {}", log.c_str());
  }
  AirlightGlEvaluator e;
  e.program_ = glCreateProgram();
  glAttachShader(e.program_, sh);
  glLinkProgram(e.program_);
  glDeleteShader(sh);
  glGetProgramiv(e.program_, GL_LINK_STATUS, &ok);
  if (!ok) return make_error("airlight_eval.comp: link failed");
  e.h_lo_ = texture_2d(tables.h_legendre, 0, 4);
  e.h_hi_ = texture_2d(tables.h_legendre, 4, 4);
  e.h_exact_ = texture_2d(tables.h_exact, 0, 2);
  e.j_lo_ = texture_3d(tables.j_legendre, 0, 4);
  e.j_hi_ = texture_3d(tables.j_legendre, 4, 4);
  e.j_exact_ = texture_3d(tables.j_exact, 0, 1);
  return e;
}

AirlightGlEvaluator::AirlightGlEvaluator(AirlightGlEvaluator&& o) noexcept
    : program_(o.program_), h_lo_(o.h_lo_), h_hi_(o.h_hi_), h_exact_(o.h_exact_), j_lo_(o.j_lo_), j_hi_(o.j_hi_),
      j_exact_(o.j_exact_) {
  o.program_ = o.h_lo_ = o.h_hi_ = o.h_exact_ = o.j_lo_ = o.j_hi_ = o.j_exact_ = 0;
}

AirlightGlEvaluator::~AirlightGlEvaluator() {
  const GLuint texs[] = {h_lo_, h_hi_, h_exact_, j_lo_, j_hi_, j_exact_};
  for (GLuint t : texs)
    if (t != 0) glDeleteTextures(1, &t);
  if (program_ != 0) glDeleteProgram(program_);
}

std::vector<float> AirlightGlEvaluator::run(int kind, const std::vector<float>& packed, std::size_t count,
                                            const AirlightPhase& phase) {
  std::vector<float> out(count, 0.0f);
  if (count == 0) return out;
  const bool exact = phase.mode == PhaseMode::kExact;
  GLuint bufs[2] = {0, 0};
  glCreateBuffers(2, bufs);
  glNamedBufferStorage(bufs[0], static_cast<GLsizeiptr>(packed.size() * sizeof(float)), packed.data(), 0);
  glNamedBufferStorage(bufs[1], static_cast<GLsizeiptr>(count * sizeof(float)), nullptr, GL_MAP_READ_BIT);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, bufs[0]);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, bufs[1]);
  // Unused samplers still need a complete texture of their type: bind the legendre/exact pair that exists.
  const GLuint h_lo = exact ? h_exact_ : h_lo_, h_hi = exact ? h_exact_ : h_hi_;
  const GLuint j_lo = exact ? j_exact_ : j_lo_, j_hi = exact ? j_exact_ : j_hi_;
  glBindTextureUnit(0, h_lo);
  glBindTextureUnit(1, h_hi);
  glBindTextureUnit(2, j_lo);
  glBindTextureUnit(3, j_hi);
  glUseProgram(program_);
  const PhaseWeights pw = phase_weights(phase);
  glUniform1i(0, kind);
  glUniform1i(1, static_cast<GLint>(count));
  glUniform1i(2, exact ? 1 : 0);
  glUniform1f(3, static_cast<float>(phase.g));
  glUniform4f(4, pw.w[0], pw.w[1], pw.w[2], pw.w[3]);
  glUniform4f(5, pw.w[4], pw.w[5], pw.w[6], pw.w[7]);
  glDispatchCompute(static_cast<GLuint>((count + 63) / 64), 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glGetNamedBufferSubData(bufs[1], 0, static_cast<GLsizeiptr>(count * sizeof(float)), out.data());
  glDeleteBuffers(2, bufs);
  return out;
}

std::vector<float> AirlightGlEvaluator::airlight(std::span<const AirlightRay> rays, const AirlightPhase& phase) {
  std::vector<float> packed;
  packed.reserve(rays.size() * 8);
  for (const auto& r : rays) {
    const float len = std::isinf(r.length) ? -1.0f : static_cast<float>(r.length);
    for (float v : {static_cast<float>(r.dsv), static_cast<float>(r.gamma), static_cast<float>(r.kt), len,
                    static_cast<float>(r.intensity), 0.0f, 0.0f, 0.0f})
      packed.push_back(v);
  }
  return run(0, packed, rays.size(), phase);
}

std::vector<float> AirlightGlEvaluator::surface(std::span<const SurfaceEvalSample> samples,
                                                const AirlightPhase& phase) {
  std::vector<float> packed;
  packed.reserve(samples.size() * 8);
  for (const auto& s : samples)
    for (double v : {s.surface.dsp, s.surface.cos_theta_s, s.surface.cos_theta_r, s.kt, s.intensity, s.surface.kd,
                     s.surface.ks, s.surface.n})
      packed.push_back(static_cast<float>(v));
  return run(1, packed, samples.size(), phase);
}

}  // namespace brume::airlight
