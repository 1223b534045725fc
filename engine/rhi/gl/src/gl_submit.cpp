// GlDevice::backend_submit: executes a validated command list through the state cache.
#include <cstring>

#include "gl_device_impl.hpp"

namespace brume::rhi::gl {

namespace {
void set_cap(GLenum cap, bool on, int& cached) {
  if (cached == static_cast<int>(on)) return;
  if (on)
    glEnable(cap);
  else
    glDisable(cap);
  cached = on;
}
}  // namespace

void GlDevice::bind_framebuffer(GLuint fb) {
  if (state_.framebuffer == fb) return;
  glBindFramebuffer(GL_FRAMEBUFFER, fb);
  state_.framebuffer = fb;
}

void GlDevice::apply_graphics_state(const GraphicsPipelineDesc& g) {
  set_cap(GL_DEPTH_TEST, g.depth.test, state_.depth_test);
  if (state_.depth_write != static_cast<int>(g.depth.write)) {
    glDepthMask(g.depth.write ? GL_TRUE : GL_FALSE);
    state_.depth_write = g.depth.write;
  }
  const GLenum func = gl_compare(g.depth.compare);
  if (state_.depth_func != func) {
    glDepthFunc(func);
    state_.depth_func = func;
  }
  set_cap(GL_DEPTH_CLAMP, g.depth.clamp, state_.depth_clamp);
  set_cap(GL_CULL_FACE, g.raster.cull != CullMode::none, state_.cull);
  if (g.raster.cull != CullMode::none) {
    const GLenum face = g.raster.cull == CullMode::back ? GL_BACK : GL_FRONT;
    if (state_.cull_face != face) {
      glCullFace(face);
      state_.cull_face = face;
    }
  }
  const GLenum front = g.raster.front_face == FrontFace::ccw ? GL_CCW : GL_CW;
  if (state_.front_face != front) {
    glFrontFace(front);
    state_.front_face = front;
  }
  const GLenum poly = g.raster.polygon == PolygonMode::line ? GL_LINE : GL_FILL;
  if (state_.polygon != poly) {
    glPolygonMode(GL_FRONT_AND_BACK, poly);
    state_.polygon = poly;
  }
  for (GLuint i = 0; i < kMaxColorTargets; ++i) {
    const BlendMode m = i < g.color_targets ? g.blend[i] : BlendMode::replace;
    const int code = static_cast<int>(m);
    if (state_.blend[i] == code) continue;
    state_.blend[i] = code;
    switch (m) {
      case BlendMode::replace: glDisablei(GL_BLEND, i); break;
      case BlendMode::additive:
        glEnablei(GL_BLEND, i);
        glBlendEquationi(i, GL_FUNC_ADD);
        glBlendFunci(i, GL_ONE, GL_ONE);
        break;
      case BlendMode::alpha:
        glEnablei(GL_BLEND, i);
        glBlendEquationi(i, GL_FUNC_ADD);
        glBlendFuncSeparatei(i, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        break;
    }
  }
}

GLintptr GlDevice::push_ring(std::span<const std::byte> data) {
  const auto align = static_cast<GLintptr>(capabilities().uniform_offset_alignment);
  GLintptr off = (ring_head_ + align - 1) / align * align;
  if (off + static_cast<GLintptr>(data.size()) > static_cast<GLintptr>(desc_.uniform_ring_bytes)) off = 0;
  // glNamedBufferSubData is ordered after earlier draws that read the old bytes (GL's implicit
  // synchronisation), so wrapping around is correct; the ring only makes stalls rare.
  glNamedBufferSubData(ring_, off, static_cast<GLsizeiptr>(data.size()), data.data());
  ring_head_ = off + static_cast<GLintptr>(data.size());
  return off;
}

// Executes one validated list: one handler per command (visit_command refuses a missing one).
// Vertex and index bindings are applied to the pipeline's VAO lazily, at the next draw.
struct GlDevice::Executor {
  struct VertexBinding {
    GLuint buffer = 0;
    GLintptr offset = 0;
  };

  GlDevice& dev;
  const CommandList& list;
  const PipelineInfo* pipeline = nullptr;
  GLuint vao = 0;
  std::array<VertexBinding, kMaxVertexBuffers> vbs{};
  bool vbs_dirty = false;
  GLuint index_buffer = 0;
  IndexType index_type = IndexType::uint32;
  std::uint64_t index_offset = 0;
  bool ib_dirty = false;

  void flush_vertex_state() {
    if (vbs_dirty) {
      for (GLuint s = 0; s < kMaxVertexBuffers; ++s)
        if (vbs[s].buffer != 0)
          glVertexArrayVertexBuffer(vao, s, vbs[s].buffer, vbs[s].offset,
                                    static_cast<GLsizei>(pipeline->graphics.vertex_layout.buffers[s].stride));
      vbs_dirty = false;
    }
    if (ib_dirty) {
      glVertexArrayElementBuffer(vao, index_buffer);
      ib_dirty = false;
    }
  }

  void operator()(const cmd::BeginRenderPass& x) {
    const RenderPassDesc& d = list.render_pass(x);
    GLuint fb = 0;
    std::uint32_t w = 0, h = 0, colors = 1;
    const FramebufferInfo* info = nullptr;
    if (d.framebuffer.valid()) {
      info = dev.framebuffer_info(d.framebuffer);
      fb = dev.framebuffers_[d.framebuffer.index];
      w = info->width;
      h = info->height;
      colors = info->color_count;
    } else {
      GLint vp[4] = {0, 0, 0, 0};
      glGetIntegerv(GL_VIEWPORT, vp);
      w = static_cast<std::uint32_t>(vp[2]);
      h = static_cast<std::uint32_t>(vp[3]);
    }
    dev.bind_framebuffer(fb);
    glViewport(d.viewport.x, d.viewport.y, static_cast<GLsizei>(d.viewport.width ? d.viewport.width : w),
               static_cast<GLsizei>(d.viewport.height ? d.viewport.height : h));
    for (std::uint32_t i = 0; i < colors; ++i) {
      if (d.colors[i].op != LoadOp::clear) continue;
      const auto& cv = d.colors[i].clear;
      if (info != nullptr && is_integer(dev.texture_info(info->desc.colors[i].texture)->format)) {
        const GLuint u[4] = {static_cast<GLuint>(cv[0]), static_cast<GLuint>(cv[1]), static_cast<GLuint>(cv[2]),
                             static_cast<GLuint>(cv[3])};
        glClearNamedFramebufferuiv(fb, GL_COLOR, static_cast<GLint>(i), u);
      } else {
        glClearNamedFramebufferfv(fb, GL_COLOR, static_cast<GLint>(i), cv.data());
      }
    }
    const bool has_depth = info == nullptr || info->desc.depth.texture.valid();
    if (has_depth && d.depth_op == LoadOp::clear) {
      if (dev.state_.depth_write != 1) {
        glDepthMask(GL_TRUE);  // clears honour the depth mask
        dev.state_.depth_write = 1;
      }
      glClearNamedFramebufferfv(fb, GL_DEPTH, 0, &d.clear_depth);
    }
  }
  void operator()(const cmd::EndRenderPass&) {}
  void operator()(const cmd::BindPipeline& x) {
    pipeline = dev.pipeline_info(x.pipeline);
    const GLuint prog = dev.programs_[pipeline->shader.index].id;
    if (dev.state_.program != prog) {
      glUseProgram(prog);
      dev.state_.program = prog;
    }
    if (pipeline->compute) return;
    vao = dev.pipelines_[x.pipeline.index].vao;
    if (dev.state_.vao != vao) {
      glBindVertexArray(vao);
      dev.state_.vao = vao;
    }
    dev.apply_graphics_state(pipeline->graphics);
    vbs_dirty = true;
    ib_dirty = true;
  }
  void operator()(const cmd::BindVertexBuffer& x) {
    vbs[x.slot] = {dev.buffers_[x.buffer.index], static_cast<GLintptr>(x.offset)};
    vbs_dirty = true;
  }
  void operator()(const cmd::BindIndexBuffer& x) {
    index_buffer = dev.buffers_[x.buffer.index];
    index_type = x.type;
    index_offset = x.offset;
    ib_dirty = true;
  }
  void operator()(const cmd::BindUniformBuffer& x) {
    const std::uint64_t size = x.size != 0 ? x.size : dev.buffer_info(x.buffer)->size - x.offset;
    glBindBufferRange(GL_UNIFORM_BUFFER, x.slot, dev.buffers_[x.buffer.index], static_cast<GLintptr>(x.offset),
                      static_cast<GLsizeiptr>(size));
  }
  void operator()(const cmd::BindStorageBuffer& x) {
    const std::uint64_t size = x.size != 0 ? x.size : dev.buffer_info(x.buffer)->size - x.offset;
    glBindBufferRange(GL_SHADER_STORAGE_BUFFER, x.slot, dev.buffers_[x.buffer.index], static_cast<GLintptr>(x.offset),
                      static_cast<GLsizeiptr>(size));
  }
  void operator()(const cmd::BindTexture& x) {
    glBindTextureUnit(x.slot, dev.textures_[x.texture.index].id);
    glBindSampler(x.slot, dev.samplers_[x.sampler.index]);
  }
  void operator()(const cmd::BindImage& x) {
    const GlTexture& t = dev.textures_[x.texture.index];
    const GLenum access = x.access == StorageAccess::read_only    ? GL_READ_ONLY
                          : x.access == StorageAccess::write_only ? GL_WRITE_ONLY
                                                                  : GL_READ_WRITE;
    glBindImageTexture(x.slot, t.id, static_cast<GLint>(x.mip), t.target == GL_TEXTURE_2D ? GL_FALSE : GL_TRUE, 0,
                       access, t.format.internal);
  }
  void operator()(const cmd::PushUniforms& x) {
    const auto bytes = list.bytes(x.data);
    const GLintptr off = dev.push_ring(bytes);
    glBindBufferRange(GL_UNIFORM_BUFFER, x.slot, dev.ring_, off, static_cast<GLsizeiptr>(bytes.size()));
  }
  void operator()(const cmd::SetViewport& x) {
    glViewport(x.viewport.x, x.viewport.y, static_cast<GLsizei>(x.viewport.width),
               static_cast<GLsizei>(x.viewport.height));
  }
  void operator()(const cmd::Draw& x) {
    flush_vertex_state();
    glDrawArraysInstancedBaseInstance(gl_primitive(pipeline->graphics.primitive), static_cast<GLint>(x.first_vertex),
                                      static_cast<GLsizei>(x.vertex_count), static_cast<GLsizei>(x.instance_count),
                                      x.first_instance);
  }
  void operator()(const cmd::DrawIndexed& x) {
    flush_vertex_state();
    const std::uint64_t isize = index_type == IndexType::uint16 ? 2 : 4;
    const auto offset = static_cast<std::uintptr_t>(index_offset + isize * x.first_index);
    glDrawElementsInstancedBaseVertexBaseInstance(
        gl_primitive(pipeline->graphics.primitive), static_cast<GLsizei>(x.index_count),
        index_type == IndexType::uint16 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT, reinterpret_cast<const void*>(offset),
        static_cast<GLsizei>(x.instance_count), x.base_vertex, x.first_instance);
  }
  void operator()(const cmd::Dispatch& x) { glDispatchCompute(x.groups.x, x.groups.y, x.groups.z); }
  void operator()(const cmd::Barrier& x) { glMemoryBarrier(gl_barrier_bits(x.flags)); }
  void operator()(const cmd::UpdateBuffer& x) {
    glNamedBufferSubData(dev.buffers_[x.buffer.index], static_cast<GLintptr>(x.offset),
                         static_cast<GLsizeiptr>(x.data.size), list.bytes(x.data).data());
  }
  void operator()(const cmd::CopyBuffer& x) {
    glCopyNamedBufferSubData(dev.buffers_[x.src.index], dev.buffers_[x.dst.index], static_cast<GLintptr>(x.src_offset),
                             static_cast<GLintptr>(x.dst_offset), static_cast<GLsizeiptr>(x.size));
  }
  void operator()(const cmd::CopyTexture& x) {
    const TextureRegion r = dev.resolve_region(x.src, x.src_region);
    const GlTexture& s = dev.textures_[x.src.index];
    const GlTexture& d = dev.textures_[x.dst.index];
    glCopyImageSubData(s.id, s.target, static_cast<GLint>(r.mip), static_cast<GLint>(r.x), static_cast<GLint>(r.y),
                       static_cast<GLint>(r.z), d.id, d.target, static_cast<GLint>(x.dst_mip),
                       static_cast<GLint>(x.dst_x), static_cast<GLint>(x.dst_y), static_cast<GLint>(x.dst_z),
                       static_cast<GLsizei>(r.width), static_cast<GLsizei>(r.height), static_cast<GLsizei>(r.depth));
  }
  void operator()(const cmd::PushDebugGroup& x) {
    const auto name = list.text(x.name);
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, static_cast<GLsizei>(name.size()), name.data());
  }
  void operator()(const cmd::PopDebugGroup&) { glPopDebugGroup(); }
  void operator()(const cmd::DebugLabel& x) {
    const auto name = list.text(x.name);
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 0, GL_DEBUG_SEVERITY_NOTIFICATION,
                         static_cast<GLsizei>(name.size()), name.data());
  }
  void operator()(const cmd::BeginTimer& x) { glQueryCounter(dev.timers_[x.timer.index].begin, GL_TIMESTAMP); }
  void operator()(const cmd::EndTimer& x) { glQueryCounter(dev.timers_[x.timer.index].end, GL_TIMESTAMP); }
};

Status GlDevice::backend_submit(const CommandList& list) {
  Executor exec{*this, list};
  for (const Command& c : list.commands()) visit_command(exec, c);
  return {};
}

}  // namespace brume::rhi::gl
