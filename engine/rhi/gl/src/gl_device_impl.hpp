// GlDevice: the Device backend over OpenGL 4.5 core DSA objects, with a small state cache.
#pragma once

#include <glad/gl.h>

#include <array>
#include <vector>

#include "brume/rhi/gl/gl_device.hpp"
#include "gl_formats.hpp"

namespace brume::rhi::gl {

struct GlTexture {
  GLuint id = 0;
  GLenum target = 0;
  GlFormat format;
  bool owned = true;  // false for a host's texture (import_texture): destroy forgets it, never deletes it
};
struct GlProgram {
  GLuint id = 0;
};
struct GlPipeline {
  GLuint vao = 0;  // graphics only
};
struct GlTimer {
  GLuint begin = 0, end = 0;
};

// What GL currently has set, so redundant state calls are skipped.
struct StateCache {
  GLuint program = 0xffffffffu;
  GLuint vao = 0xffffffffu;
  GLuint framebuffer = 0xffffffffu;
  int depth_test = -1, depth_write = -1, depth_clamp = -1, cull = -1;
  GLenum depth_func = 0, cull_face = 0, front_face = 0, polygon = 0;
  std::array<int, kMaxColorTargets> blend{-1, -1, -1, -1, -1, -1, -1, -1};
};

class GlDevice final : public Device {
 public:
  GlDevice(const Capabilities& caps, const GlDeviceDesc& desc);
  ~GlDevice() override;
  std::string_view backend_name() const override { return "gl"; }
  void finish() override { glFinish(); }
  void invalidate_state_cache() override { state_ = StateCache{}; }
  // Wraps the host's GL texture `name` (texture_import.hpp): the validation layer records `desc`,
  // the backend checks the GL object against it instead of creating one.
  Result<TextureHandle> import_texture(GLuint name, const TextureDesc& desc);

 protected:
  Status backend_create(BufferHandle h, const BufferDesc& d) override;
  Status backend_create(TextureHandle h, const TextureDesc& d) override;
  Status backend_create(SamplerHandle h, const SamplerDesc& d) override;
  Status backend_create(ShaderHandle h, const ShaderDesc& d) override;
  Status backend_create(PipelineHandle h, const PipelineInfo& p) override;
  Status backend_create(FramebufferHandle h, const FramebufferInfo& f) override;
  Status backend_create(TimerHandle h, const TimerInfo& t) override;
  void backend_destroy(BufferHandle h) override;
  void backend_destroy(TextureHandle h) override;
  void backend_destroy(SamplerHandle h) override;
  void backend_destroy(ShaderHandle h) override;
  void backend_destroy(PipelineHandle h) override;
  void backend_destroy(FramebufferHandle h) override;
  void backend_destroy(TimerHandle h) override;
  Status backend_update_buffer(BufferHandle h, std::uint64_t offset, std::span<const std::byte> data) override;
  Status backend_update_texture(TextureHandle h, const TextureRegion& r, std::span<const std::byte> data) override;
  Status backend_read_buffer(BufferHandle h, std::uint64_t offset, std::span<std::byte> out) override;
  Status backend_read_texture(TextureHandle h, const TextureRegion& r, std::span<std::byte> out) override;
  Status backend_submit(const CommandList& list) override;
  Result<std::optional<std::uint64_t>> backend_timer_result(TimerHandle h) override;
  Status backend_timer_mark(TimerHandle h, bool end) override {
    glQueryCounter(end ? timers_[h.index].end : timers_[h.index].begin, GL_TIMESTAMP);
    return {};
  }

 private:
  struct Executor;
  template <class T>
  static T& slot(std::vector<T>& v, std::uint32_t index) {
    if (v.size() <= index) v.resize(index + 1);
    return v[index];
  }
  void apply_graphics_state(const GraphicsPipelineDesc& g);
  void bind_framebuffer(GLuint fb);
  GLintptr push_ring(std::span<const std::byte> data);

  GlDeviceDesc desc_;
  std::vector<GLuint> buffers_;
  std::vector<GlTexture> textures_;
  std::vector<GLuint> samplers_;
  std::vector<GlProgram> programs_;
  std::vector<GlPipeline> pipelines_;
  std::vector<GLuint> framebuffers_;
  std::vector<GlTimer> timers_;
  StateCache state_;
  GLuint ring_ = 0;
  GLintptr ring_head_ = 0;
  GLuint pending_import_ = 0;  // set by import_texture() around its create_texture() call
};

}  // namespace brume::rhi::gl
