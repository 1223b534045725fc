// GlDevice: context checks, capabilities from GL limits, resource creation, transfers and readback.
#include <cstring>

#include "brume/base/log.hpp"
#include "gl_device_impl.hpp"
#include "gl_texture_import.hpp"

namespace brume::rhi {

namespace gl {

namespace {

GLint get_int(GLenum e) {
  GLint v = 0;
  glGetIntegerv(e, &v);
  return v;
}
GLint get_int_i(GLenum e, GLuint i) {
  GLint v = 0;
  glGetIntegeri_v(e, i, &v);
  return v;
}
std::uint32_t u32(GLint v) { return v > 0 ? static_cast<std::uint32_t>(v) : 0u; }

void label(GLenum kind, GLuint id, std::string_view name) {
  if (!name.empty()) glObjectLabel(kind, id, static_cast<GLsizei>(name.size()), name.data());
}

std::string_view stage_name(GLenum stage) {
  switch (stage) {
    case GL_VERTEX_SHADER: return "vertex";
    case GL_GEOMETRY_SHADER: return "geometry";
    case GL_FRAGMENT_SHADER: return "fragment";
    case GL_COMPUTE_SHADER: return "compute";
    default: return "shader";
  }
}

}  // namespace

GlDevice::GlDevice(const Capabilities& caps, const GlDeviceDesc& desc) : Device(caps), desc_(desc) {
  glCreateBuffers(1, &ring_);
  glNamedBufferStorage(ring_, desc_.uniform_ring_bytes, nullptr, GL_DYNAMIC_STORAGE_BIT);
  label(GL_BUFFER, ring_, "brume-uniform-ring");
  // Compile errors come back as rhi::Error with file:line; the compiler's duplicate KHR_debug
  // messages would count as GL errors in tests that check a failure on purpose.
  glDebugMessageControl(GL_DEBUG_SOURCE_SHADER_COMPILER, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_FALSE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
}

GlDevice::~GlDevice() {
  destroy_all();
  glDeleteBuffers(1, &ring_);
}

// ---- buffers ----
Status GlDevice::backend_create(BufferHandle h, const BufferDesc& d) {
  GLuint id = 0;
  glCreateBuffers(1, &id);
  glNamedBufferStorage(id, static_cast<GLsizeiptr>(d.size), d.initial_data.empty() ? nullptr : d.initial_data.data(),
                       GL_DYNAMIC_STORAGE_BIT);
  if (d.initial_data.empty()) glClearNamedBufferData(id, GL_R8, GL_RED, GL_UNSIGNED_BYTE, nullptr);
  label(GL_BUFFER, id, d.name);
  slot(buffers_, h.index) = id;
  return {};
}
void GlDevice::backend_destroy(BufferHandle h) {
  glDeleteBuffers(1, &buffers_[h.index]);
  buffers_[h.index] = 0;
}
Status GlDevice::backend_update_buffer(BufferHandle h, std::uint64_t offset, std::span<const std::byte> data) {
  // Immediate transfers are ordered after every submitted list, shader stores included.
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glNamedBufferSubData(buffers_[h.index], static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(data.size()),
                       data.data());
  return {};
}
Status GlDevice::backend_read_buffer(BufferHandle h, std::uint64_t offset, std::span<std::byte> out) {
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);  // shader writes become visible to the read
  glGetNamedBufferSubData(buffers_[h.index], static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(out.size()),
                          out.data());
  return {};
}

// ---- textures ----
Status GlDevice::backend_create(TextureHandle h, const TextureDesc& d) {
  if (pending_import_ != 0) {
    auto t = check_host_texture(pending_import_, d);
    BRUME_TRY(t);
    slot(textures_, h.index) = *t;
    return {};
  }
  GlTexture t{0, gl_target(d.type), gl_format(d.format)};
  glCreateTextures(t.target, 1, &t.id);
  const auto levels = static_cast<GLsizei>(d.mip_levels);
  const auto w = static_cast<GLsizei>(d.width), hh = static_cast<GLsizei>(d.height);
  const auto depth = static_cast<GLsizei>(d.depth_or_layers);
  switch (d.type) {
    case TextureType::tex2d:
    case TextureType::cube: glTextureStorage2D(t.id, levels, t.format.internal, w, hh); break;
    case TextureType::tex2d_array:
    case TextureType::tex3d: glTextureStorage3D(t.id, levels, t.format.internal, w, hh, depth); break;
  }
  // Integer textures are incomplete with the default linear filters; samplers override these anyway.
  glTextureParameteri(t.id, GL_TEXTURE_MIN_FILTER, is_integer(d.format) ? GL_NEAREST : GL_LINEAR);
  glTextureParameteri(t.id, GL_TEXTURE_MAG_FILTER, is_integer(d.format) ? GL_NEAREST : GL_LINEAR);
  glTextureParameteri(t.id, GL_TEXTURE_MAX_LEVEL, levels - 1);
  for (GLint m = 0; m < levels; ++m) glClearTexImage(t.id, m, t.format.format, t.format.type, nullptr);
  label(GL_TEXTURE, t.id, d.name);
  slot(textures_, h.index) = t;
  return {};
}
void GlDevice::backend_destroy(TextureHandle h) {
  if (textures_[h.index].owned) glDeleteTextures(1, &textures_[h.index].id);
  textures_[h.index] = {};
}
Status GlDevice::backend_update_texture(TextureHandle h, const TextureRegion& r, std::span<const std::byte> data) {
  const GlTexture& t = textures_[h.index];
  const auto mip = static_cast<GLint>(r.mip);
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);  // ordered after shader stores of submitted lists
  if (t.target == GL_TEXTURE_2D)
    glTextureSubImage2D(t.id, mip, static_cast<GLint>(r.x), static_cast<GLint>(r.y), static_cast<GLsizei>(r.width),
                        static_cast<GLsizei>(r.height), t.format.format, t.format.type, data.data());
  else
    glTextureSubImage3D(t.id, mip, static_cast<GLint>(r.x), static_cast<GLint>(r.y), static_cast<GLint>(r.z),
                        static_cast<GLsizei>(r.width), static_cast<GLsizei>(r.height), static_cast<GLsizei>(r.depth),
                        t.format.format, t.format.type, data.data());
  return {};
}
Status GlDevice::backend_read_texture(TextureHandle h, const TextureRegion& r, std::span<std::byte> out) {
  const GlTexture& t = textures_[h.index];
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT);
  glGetTextureSubImage(t.id, static_cast<GLint>(r.mip), static_cast<GLint>(r.x), static_cast<GLint>(r.y),
                       static_cast<GLint>(r.z), static_cast<GLsizei>(r.width), static_cast<GLsizei>(r.height),
                       static_cast<GLsizei>(r.depth), t.format.format, t.format.type,
                       static_cast<GLsizei>(out.size()), out.data());
  return {};
}

// ---- samplers ----
Status GlDevice::backend_create(SamplerHandle h, const SamplerDesc& d) {
  GLuint id = 0;
  glCreateSamplers(1, &id);
  glSamplerParameteri(id, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(gl_min_filter(d.min_filter, d.mip_filter)));
  glSamplerParameteri(id, GL_TEXTURE_MAG_FILTER, d.mag_filter == Filter::linear ? GL_LINEAR : GL_NEAREST);
  glSamplerParameteri(id, GL_TEXTURE_WRAP_S, static_cast<GLint>(gl_wrap(d.wrap_u)));
  glSamplerParameteri(id, GL_TEXTURE_WRAP_T, static_cast<GLint>(gl_wrap(d.wrap_v)));
  glSamplerParameteri(id, GL_TEXTURE_WRAP_R, static_cast<GLint>(gl_wrap(d.wrap_w)));
  glSamplerParameterf(id, GL_TEXTURE_MIN_LOD, d.min_lod);
  glSamplerParameterf(id, GL_TEXTURE_MAX_LOD, d.max_lod);
  if (d.max_anisotropy > 1.0f && GLAD_GL_EXT_texture_filter_anisotropic)
    glSamplerParameterf(id, GL_TEXTURE_MAX_ANISOTROPY_EXT, d.max_anisotropy);
  if (d.compare) {
    glSamplerParameteri(id, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glSamplerParameteri(id, GL_TEXTURE_COMPARE_FUNC, static_cast<GLint>(gl_compare(d.compare_op)));
  }
  label(GL_SAMPLER, id, d.name);
  slot(samplers_, h.index) = id;
  return {};
}
void GlDevice::backend_destroy(SamplerHandle h) {
  glDeleteSamplers(1, &samplers_[h.index]);
  samplers_[h.index] = 0;
}

// ---- shaders ----
Status GlDevice::backend_create(ShaderHandle h, const ShaderDesc& d) {
  const std::string_view name = shader_info(h)->name;
  struct Stage {
    GLenum type;
    const StageSource* src;
  };
  const Stage stages[] = {{GL_VERTEX_SHADER, &d.vertex},
                          {GL_GEOMETRY_SHADER, &d.geometry},
                          {GL_FRAGMENT_SHADER, &d.fragment},
                          {GL_COMPUTE_SHADER, &d.compute}};
  std::vector<GLuint> shaders;
  const auto cleanup = [&] {
    for (GLuint s : shaders) glDeleteShader(s);
  };
  for (const Stage& st : stages) {
    if (st.src->empty()) continue;
    const GLuint s = glCreateShader(st.type);
    shaders.push_back(s);
    const GLchar* text = st.src->source.data();
    const auto len = static_cast<GLint>(st.src->source.size());
    glShaderSource(s, 1, &text, &len);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      GLint log_len = 0;
      glGetShaderiv(s, GL_INFO_LOG_LENGTH, &log_len);
      std::string log(static_cast<std::size_t>(std::max(log_len, 1)), '\0');
      glGetShaderInfoLog(s, log_len, nullptr, log.data());
      log.resize(std::strlen(log.c_str()));
      cleanup();
      return rhi_error(ErrorCode::shader_compile, "{}",
                       format_shader_log(name, stage_name(st.type), st.src->source, st.src->files, log));
    }
  }
  const GLuint prog = glCreateProgram();
  for (GLuint s : shaders) glAttachShader(prog, s);
  glLinkProgram(prog);
  for (GLuint s : shaders) glDetachShader(prog, s);
  cleanup();
  GLint ok = 0;
  glGetProgramiv(prog, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint log_len = 0;
    glGetProgramiv(prog, GL_INFO_LOG_LENGTH, &log_len);
    std::string log(static_cast<std::size_t>(std::max(log_len, 1)), '\0');
    glGetProgramInfoLog(prog, log_len, nullptr, log.data());
    log.resize(std::strlen(log.c_str()));
    glDeleteProgram(prog);
    return rhi_error(ErrorCode::shader_link, "shader {}: link failed: {}", name, log);
  }
  if (!d.compute.empty()) {
    GLint size[3] = {0, 0, 0};
    glGetProgramiv(prog, GL_COMPUTE_WORK_GROUP_SIZE, size);
    const Uint3 actual{u32(size[0]), u32(size[1]), u32(size[2])};
    if (!(actual == d.local_size)) {
      glDeleteProgram(prog);
      return rhi_error(ErrorCode::shader_local_size, "shader {}: ShaderDesc says local size {}x{}x{}, GLSL has {}x{}x{}",
                       name, d.local_size.x, d.local_size.y, d.local_size.z, actual.x, actual.y, actual.z);
    }
  }
  label(GL_PROGRAM, prog, name);
  slot(programs_, h.index) = {prog};
  return {};
}
void GlDevice::backend_destroy(ShaderHandle h) {
  if (state_.program == programs_[h.index].id) state_.program = 0xffffffffu;
  glDeleteProgram(programs_[h.index].id);
  programs_[h.index] = {};
}

// ---- pipelines ----
Status GlDevice::backend_create(PipelineHandle h, const PipelineInfo& p) {
  GlPipeline gp;
  if (!p.compute) {
    glCreateVertexArrays(1, &gp.vao);
    const VertexLayout& vl = p.graphics.vertex_layout;
    for (GLuint a = 0; a < kMaxVertexAttributes; ++a) {
      const VertexAttribute& va = vl.attributes[a];
      if (va.format == VertexFormat::none) continue;
      const GlVertexFormat f = gl_vertex_format(va.format);
      glEnableVertexArrayAttrib(gp.vao, a);
      if (f.integer)
        glVertexArrayAttribIFormat(gp.vao, a, f.size, f.type, va.offset);
      else
        glVertexArrayAttribFormat(gp.vao, a, f.size, f.type, f.normalized ? GL_TRUE : GL_FALSE, va.offset);
      glVertexArrayAttribBinding(gp.vao, a, va.buffer_slot);
    }
    for (GLuint b = 0; b < kMaxVertexBuffers; ++b)
      if (vl.buffers[b].per_instance) glVertexArrayBindingDivisor(gp.vao, b, 1);
    label(GL_VERTEX_ARRAY, gp.vao, p.name);
  }
  slot(pipelines_, h.index) = gp;
  return {};
}
void GlDevice::backend_destroy(PipelineHandle h) {
  if (pipelines_[h.index].vao != 0) {
    if (state_.vao == pipelines_[h.index].vao) state_.vao = 0xffffffffu;
    glDeleteVertexArrays(1, &pipelines_[h.index].vao);
  }
  pipelines_[h.index] = {};
}

// ---- framebuffers ----
Status GlDevice::backend_create(FramebufferHandle h, const FramebufferInfo& f) {
  GLuint fb = 0;
  glCreateFramebuffers(1, &fb);
  const auto attach = [&](GLenum point, const Attachment& a) {
    const GlTexture& t = textures_[a.texture.index];
    if (a.layered || t.target == GL_TEXTURE_2D)
      glNamedFramebufferTexture(fb, point, t.id, static_cast<GLint>(a.mip));
    else
      glNamedFramebufferTextureLayer(fb, point, t.id, static_cast<GLint>(a.mip), static_cast<GLint>(a.layer));
  };
  std::array<GLenum, kMaxColorTargets> draw{};
  for (std::uint32_t i = 0; i < f.color_count; ++i) {
    attach(GL_COLOR_ATTACHMENT0 + i, f.desc.colors[i]);
    draw[i] = GL_COLOR_ATTACHMENT0 + i;
  }
  if (f.desc.depth.texture.valid()) attach(GL_DEPTH_ATTACHMENT, f.desc.depth);
  if (f.color_count > 0)
    glNamedFramebufferDrawBuffers(fb, static_cast<GLsizei>(f.color_count), draw.data());
  else
    glNamedFramebufferDrawBuffer(fb, GL_NONE);
  const GLenum status = glCheckNamedFramebufferStatus(fb, GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    glDeleteFramebuffers(1, &fb);
    return rhi_error(ErrorCode::gl_backend, "framebuffer '{}': incomplete (status 0x{:x})", f.name, status);
  }
  label(GL_FRAMEBUFFER, fb, f.name);
  slot(framebuffers_, h.index) = fb;
  return {};
}
void GlDevice::backend_destroy(FramebufferHandle h) {
  if (state_.framebuffer == framebuffers_[h.index]) state_.framebuffer = 0xffffffffu;
  glDeleteFramebuffers(1, &framebuffers_[h.index]);
  framebuffers_[h.index] = 0;
}

// ---- timers ----
Status GlDevice::backend_create(TimerHandle h, const TimerInfo&) {
  GlTimer t;
  glCreateQueries(GL_TIMESTAMP, 1, &t.begin);
  glCreateQueries(GL_TIMESTAMP, 1, &t.end);
  slot(timers_, h.index) = t;
  return {};
}
void GlDevice::backend_destroy(TimerHandle h) {
  glDeleteQueries(1, &timers_[h.index].begin);
  glDeleteQueries(1, &timers_[h.index].end);
  timers_[h.index] = {};
}
Result<std::optional<std::uint64_t>> GlDevice::backend_timer_result(TimerHandle h) {
  const GlTimer& t = timers_[h.index];
  GLint available = 0;
  glGetQueryObjectiv(t.end, GL_QUERY_RESULT_AVAILABLE, &available);
  if (!available) return std::optional<std::uint64_t>{};
  GLuint64 begin = 0, end = 0;
  glGetQueryObjectui64v(t.begin, GL_QUERY_RESULT, &begin);
  glGetQueryObjectui64v(t.end, GL_QUERY_RESULT, &end);
  return std::optional<std::uint64_t>(end > begin ? end - begin : 0);
}

}  // namespace gl

Result<std::unique_ptr<Device>> create_gl_device(const GlDeviceDesc& desc) {
  if (glad_glGetString == nullptr || glad_glCreateBuffers == nullptr)
    return rhi_error(ErrorCode::gl_context, "create_gl_device: GL entry points are not loaded (no context was made)");
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  if (version == nullptr)
    return rhi_error(ErrorCode::gl_context, "create_gl_device: no OpenGL context is current on this thread");
  GLint major = 0, minor = 0, mask = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  if (major * 10 + minor < 45 || (mask & GL_CONTEXT_CORE_PROFILE_BIT) == 0)
    return rhi_error(ErrorCode::gl_context, "create_gl_device: needs OpenGL 4.5 core, the context is {} ({} profile)",
                     version, (mask & GL_CONTEXT_CORE_PROFILE_BIT) ? "core" : "compatibility");
  // Everything used is core 4.5 (DSA, KHR_debug, compute, timer queries, depth clamp, copy image).
  using gl::get_int;
  using gl::u32;
  Capabilities caps;
  caps.compute = true;
  caps.geometry_shaders = true;
  GLint timestamp_bits = 0;
  glGetQueryiv(GL_TIMESTAMP, GL_QUERY_COUNTER_BITS, &timestamp_bits);
  caps.timer_queries = timestamp_bits > 0;
  caps.depth_clamp = true;
  caps.polygon_mode_line = true;
  caps.default_framebuffer = desc.default_framebuffer;
  caps.max_color_targets = std::min({kMaxColorTargets, u32(get_int(GL_MAX_COLOR_ATTACHMENTS)),
                                     u32(get_int(GL_MAX_DRAW_BUFFERS))});
  caps.max_texture_size_2d = u32(get_int(GL_MAX_TEXTURE_SIZE));
  caps.max_texture_size_3d = u32(get_int(GL_MAX_3D_TEXTURE_SIZE));
  caps.max_array_layers = u32(get_int(GL_MAX_ARRAY_TEXTURE_LAYERS));
  caps.max_compute_invocations = u32(get_int(GL_MAX_COMPUTE_WORK_GROUP_INVOCATIONS));
  caps.max_compute_group_count = std::min({u32(gl::get_int_i(GL_MAX_COMPUTE_WORK_GROUP_COUNT, 0)),
                                           u32(gl::get_int_i(GL_MAX_COMPUTE_WORK_GROUP_COUNT, 1)),
                                           u32(gl::get_int_i(GL_MAX_COMPUTE_WORK_GROUP_COUNT, 2))});
  caps.max_uniform_block_size = u32(get_int(GL_MAX_UNIFORM_BLOCK_SIZE));
  caps.uniform_offset_alignment = std::max(1u, u32(get_int(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT)));
  caps.storage_offset_alignment = std::max(1u, u32(get_int(GL_SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT)));
  caps.max_uniform_bindings = std::min(16u, u32(get_int(GL_MAX_UNIFORM_BUFFER_BINDINGS)));
  caps.max_storage_bindings = std::min(16u, u32(get_int(GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS)));
  caps.max_texture_bindings = std::min(16u, u32(get_int(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS)));
  caps.max_image_bindings = std::min(8u, u32(get_int(GL_MAX_IMAGE_UNITS)));
  if (caps.max_color_targets < 1 || caps.max_storage_bindings < 8 || caps.max_image_bindings < 8)
    return rhi_error(ErrorCode::gl_context, "create_gl_device: the driver's limits are below GL 4.5's minimums");
  BRUME_LOG_DEBUG("rhi gl: {} | {}", reinterpret_cast<const char*>(glGetString(GL_RENDERER)), version);
  return std::unique_ptr<Device>(std::make_unique<gl::GlDevice>(caps, desc));
}

}  // namespace brume::rhi
