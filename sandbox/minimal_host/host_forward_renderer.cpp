// The minimal host's forward renderer: its shaders, its meshes, its one pass (sky, then geometry).
#include "host_forward_renderer.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <algorithm>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace minimal_host {
namespace {

constexpr int kMaxLocalLights = 64;
constexpr int kMaxSuns = 4;

constexpr const char* kVertex = R"(#version 450 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_view_proj;
uniform mat4 u_model;
uniform mat4 u_normal_matrix;
out vec3 v_world;
out vec3 v_normal;
void main() {
  vec4 w = u_model * vec4(a_position, 1.0);
  v_world = w.xyz;
  v_normal = mat3(u_normal_matrix) * a_normal;
  gl_Position = u_view_proj * w;
}
)";

// Lambert of every light: I / d^2 (windowed by the range, squared cone ramp for spots), the sun's
// irradiance, the sky's diffuse irradiance on the normal; emission. Both faces are lit (open meshes).
constexpr const char* kFragment = R"(#version 450 core
in vec3 v_world;
in vec3 v_normal;
layout(location = 0) out vec4 o_color;
uniform vec3 u_kd;
uniform vec3 u_emission;
uniform vec3 u_eye;
uniform vec4 u_sky_zenith;   // w = 1 when there is a sky
uniform vec3 u_sky_horizon;
uniform vec4 u_extinction;   // w = 1: attenuate light over its path to the surface
uniform int u_local_count;
uniform vec4 u_local_position[64];   // xyz m, w range m (0 = unbounded)
uniform vec4 u_local_intensity[64];  // rgb W/sr, w = 1 for a spot
uniform vec4 u_local_cone[64];       // spot axis xyz, w cos_outer
uniform float u_local_cos_inner[64];
uniform int u_sun_count;
uniform vec3 u_sun_travel[4];
uniform vec3 u_sun_irradiance[4];
const float kPi = 3.14159265358979;
vec3 sky_irradiance(vec3 n) {
  float c = clamp(n.y, -1.0, 1.0);
  float a = acos(c);
  float s = sqrt(max(1.0 - c * c, 0.0));
  return kPi * u_sky_horizon + (u_sky_zenith.rgb - u_sky_horizon) * ((2.0 / 3.0) * ((kPi - a) * c + s));
}
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 color = u_emission;
  if (u_sky_zenith.w > 0.5) color += u_kd * sky_irradiance(n);
  for (int i = 0; i < u_local_count; ++i) {
    vec3 to_light = u_local_position[i].xyz - v_world;
    float d2 = max(dot(to_light, to_light), 1e-8);
    vec3 l = to_light * inversesqrt(d2);
    float e = 1.0 / d2;
    float range = u_local_position[i].w;
    if (range > 0.0) {
      float q = d2 / (range * range);
      float w = clamp(1.0 - q * q, 0.0, 1.0);
      e *= w * w;
    }
    if (u_local_intensity[i].w > 0.5) {
      float cd = -dot(l, u_local_cone[i].xyz);
      float t = clamp((cd - u_local_cone[i].w) / max(u_local_cos_inner[i] - u_local_cone[i].w, 1e-3), 0.0, 1.0);
      e *= t * t;
    }
    vec3 att = u_extinction.w > 0.5 ? exp(-u_extinction.xyz * sqrt(d2)) : vec3(1.0);
    color += u_local_intensity[i].rgb * att * e * u_kd * max(dot(n, l), 0.0);
  }
  for (int i = 0; i < u_sun_count; ++i) color += u_sun_irradiance[i] * u_kd * max(dot(n, -u_sun_travel[i]), 0.0);
  o_color = vec4(color, 1.0);
}
)";

// The sky behind everything: a full-screen triangle at the far plane, the sky's radiance along each view ray.
constexpr const char* kSkyVertex = R"(#version 450 core
out vec2 v_ndc;
void main() {
  vec2 p = vec2((gl_VertexID & 1) * 4 - 1, (gl_VertexID & 2) * 2 - 1);
  v_ndc = p;
  gl_Position = vec4(p, 1.0, 1.0);
}
)";
constexpr const char* kSkyFragment = R"(#version 450 core
in vec2 v_ndc;
layout(location = 0) out vec4 o_color;
uniform mat4 u_inv_view_proj;
uniform vec3 u_eye;
uniform vec4 u_sky_zenith;
uniform vec3 u_sky_horizon;
void main() {
  vec4 far = u_inv_view_proj * vec4(v_ndc, 1.0, 1.0);
  vec3 dir = normalize(far.xyz / far.w - u_eye);
  o_color = vec4(u_sky_zenith.w > 0.5 ? mix(u_sky_horizon, u_sky_zenith.rgb, max(dir.y, 0.0)) : vec3(0.0), 1.0);
}
)";

GLuint compile(GLenum stage, const char* source, std::string& error) {
  const GLuint s = glCreateShader(stage);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    error = std::string("host shader: ") + log;
    glDeleteShader(s);
    return 0;
  }
  return s;
}

GLuint link(const char* vertex, const char* fragment, std::string& error) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex, error);
  if (vs == 0) return 0;
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment, error);
  if (fs == 0) {
    glDeleteShader(vs);
    return 0;
  }
  const GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    error = std::string("host program: ") + log;
    glDeleteProgram(p);
    return 0;
  }
  return p;
}

GLint at(GLuint program, const char* name) { return glGetUniformLocation(program, name); }

}  // namespace

std::unique_ptr<HostForwardRenderer> HostForwardRenderer::create(const brume::scene::SceneData& assets,
                                                                 std::uint32_t width, std::uint32_t height,
                                                                 std::string& error) {
  std::unique_ptr<HostForwardRenderer> r(new HostForwardRenderer());
  r->width_ = width;
  r->height_ = height;
  r->program_ = link(kVertex, kFragment, error);
  if (r->program_ == 0) return nullptr;
  r->sky_program_ = link(kSkyVertex, kSkyFragment, error);
  if (r->sky_program_ == 0) return nullptr;
  glCreateVertexArrays(1, &r->empty_vao_);
  const auto w = static_cast<GLsizei>(width), h = static_cast<GLsizei>(height);
  glCreateTextures(GL_TEXTURE_2D, 1, &r->color_);
  glTextureStorage2D(r->color_, 1, GL_RGBA16F, w, h);
  glCreateTextures(GL_TEXTURE_2D, 1, &r->depth_);
  glTextureStorage2D(r->depth_, 1, GL_DEPTH_COMPONENT32F, w, h);
  glCreateFramebuffers(1, &r->framebuffer_);
  glNamedFramebufferTexture(r->framebuffer_, GL_COLOR_ATTACHMENT0, r->color_, 0);
  glNamedFramebufferTexture(r->framebuffer_, GL_DEPTH_ATTACHMENT, r->depth_, 0);
  if (glCheckNamedFramebufferStatus(r->framebuffer_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    error = "host framebuffer incomplete";
    return nullptr;
  }
  // The host's material model: kd = base colour x (1 - metallic), emission as given.
  for (const brume::scene::MeshData& mesh : assets.meshes) {
    std::vector<Primitive>& out = r->meshes_.emplace_back();
    for (const brume::scene::Primitive& p : mesh.primitives) {
      if (p.indices.empty() || p.positions.empty()) continue;
      Primitive gp;
      const brume::scene::Material m =
          p.material >= 0 ? assets.materials[static_cast<std::size_t>(p.material)] : brume::scene::Material{};
      gp.kd = glm::vec3(m.base_color_factor) * (1.0f - std::clamp(m.metallic_factor, 0.0f, 1.0f));
      gp.emission = m.emissive_factor;
      std::vector<float> v(p.positions.size() * 6);
      for (std::size_t i = 0; i < p.positions.size(); ++i) {
        const glm::vec3 n = i < p.normals.size() ? p.normals[i] : glm::vec3(0, 1, 0);
        for (int c = 0; c < 3; ++c) {
          v[i * 6 + static_cast<std::size_t>(c)] = p.positions[i][c];
          v[i * 6 + 3 + static_cast<std::size_t>(c)] = n[c];
        }
      }
      glCreateBuffers(1, &gp.vbo);
      glNamedBufferStorage(gp.vbo, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), 0);
      glCreateBuffers(1, &gp.ibo);
      glNamedBufferStorage(gp.ibo, static_cast<GLsizeiptr>(p.indices.size() * sizeof(std::uint32_t)), p.indices.data(), 0);
      glCreateVertexArrays(1, &gp.vao);
      glVertexArrayVertexBuffer(gp.vao, 0, gp.vbo, 0, 6 * sizeof(float));
      glVertexArrayElementBuffer(gp.vao, gp.ibo);
      glEnableVertexArrayAttrib(gp.vao, 0);
      glEnableVertexArrayAttrib(gp.vao, 1);
      glVertexArrayAttribFormat(gp.vao, 0, 3, GL_FLOAT, GL_FALSE, 0);
      glVertexArrayAttribFormat(gp.vao, 1, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float));
      glVertexArrayAttribBinding(gp.vao, 0, 0);
      glVertexArrayAttribBinding(gp.vao, 1, 0);
      gp.index_count = static_cast<std::int32_t>(p.indices.size());
      out.push_back(gp);
    }
  }
  return r;
}

HostForwardRenderer::~HostForwardRenderer() {
  for (auto& mesh : meshes_)
    for (Primitive& p : mesh) {
      glDeleteVertexArrays(1, &p.vao);
      glDeleteBuffers(1, &p.vbo);
      glDeleteBuffers(1, &p.ibo);
    }
  glDeleteFramebuffers(1, &framebuffer_);
  glDeleteTextures(1, &color_);
  glDeleteTextures(1, &depth_);
  glDeleteVertexArrays(1, &empty_vao_);
  if (program_ != 0) glDeleteProgram(program_);
  if (sky_program_ != 0) glDeleteProgram(sky_program_);
}

void HostForwardRenderer::draw(const HostWorld& world, const brume::render::FrameView& view, bool fog) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, static_cast<GLsizei>(width_), static_cast<GLsizei>(height_));
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glDepthMask(GL_TRUE);
  const float clear_depth = 1.0f;
  glClearNamedFramebufferfv(framebuffer_, GL_DEPTH, 0, &clear_depth);

  const brume::render::CameraView& cam = view.camera;
  const glm::vec4 zenith(view.sky.zenith_radiance_w_per_m2_sr, view.sky.present ? 1.0f : 0.0f);
  const glm::vec3 horizon = view.sky.horizon_radiance_w_per_m2_sr;
  // The sky first, at the far plane, not written into the depth (which keeps 1 there).
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glUseProgram(sky_program_);
  glUniformMatrix4fv(at(sky_program_, "u_inv_view_proj"), 1, GL_FALSE, glm::value_ptr(cam.inv_view_proj));
  glUniform3fv(at(sky_program_, "u_eye"), 1, glm::value_ptr(cam.position_m));
  glUniform4fv(at(sky_program_, "u_sky_zenith"), 1, glm::value_ptr(zenith));
  glUniform3fv(at(sky_program_, "u_sky_horizon"), 1, glm::value_ptr(horizon));
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glUseProgram(program_);
  glUniformMatrix4fv(at(program_, "u_view_proj"), 1, GL_FALSE, glm::value_ptr(cam.view_proj));
  glUniform3fv(at(program_, "u_eye"), 1, glm::value_ptr(cam.position_m));
  glUniform4fv(at(program_, "u_sky_zenith"), 1, glm::value_ptr(zenith));
  glUniform3fv(at(program_, "u_sky_horizon"), 1, glm::value_ptr(horizon));
  const bool attenuate = fog && view.medium.present;
  const glm::vec4 kt(view.medium.medium.extinction_per_m, attenuate ? 1.0f : 0.0f);
  glUniform4fv(at(program_, "u_extinction"), 1, glm::value_ptr(kt));
  std::vector<glm::vec4> pos, intensity, cone;
  std::vector<float> cos_inner;
  for (std::size_t i = 0; i < view.point_lights.size() && pos.size() < kMaxLocalLights; ++i) {
    pos.emplace_back(view.point_lights.position_m[i], view.point_lights.range_m[i]);
    intensity.emplace_back(view.point_lights.intensity_w_per_sr[i], 0.0f);
    cone.emplace_back(0.0f);
    cos_inner.push_back(1.0f);
  }
  for (std::size_t i = 0; i < view.spot_lights.size() && pos.size() < kMaxLocalLights; ++i) {
    pos.emplace_back(view.spot_lights.position_m[i], view.spot_lights.range_m[i]);
    intensity.emplace_back(view.spot_lights.intensity_w_per_sr[i], 1.0f);
    cone.emplace_back(view.spot_lights.direction[i], view.spot_lights.cos_outer[i]);
    cos_inner.push_back(view.spot_lights.cos_inner[i]);
  }
  const auto n_local = static_cast<GLsizei>(pos.size());
  glUniform1i(at(program_, "u_local_count"), n_local);
  if (n_local > 0) {
    glUniform4fv(at(program_, "u_local_position"), n_local, glm::value_ptr(pos[0]));
    glUniform4fv(at(program_, "u_local_intensity"), n_local, glm::value_ptr(intensity[0]));
    glUniform4fv(at(program_, "u_local_cone"), n_local, glm::value_ptr(cone[0]));
    glUniform1fv(at(program_, "u_local_cos_inner"), n_local, cos_inner.data());
  }
  std::vector<glm::vec3> travel, irradiance;
  for (std::size_t i = 0; i < view.directional_lights.size() && travel.size() < kMaxSuns; ++i) {
    travel.push_back(view.directional_lights.direction[i]);
    irradiance.push_back(view.directional_lights.irradiance_w_per_m2[i]);
  }
  const auto n_suns = static_cast<GLsizei>(travel.size());
  glUniform1i(at(program_, "u_sun_count"), n_suns);
  if (n_suns > 0) {
    glUniform3fv(at(program_, "u_sun_travel"), n_suns, glm::value_ptr(travel[0]));
    glUniform3fv(at(program_, "u_sun_irradiance"), n_suns, glm::value_ptr(irradiance[0]));
  }
  for (const HostEntity& e : world.entities) {
    if (e.mesh < 0 || static_cast<std::size_t>(e.mesh) >= meshes_.size()) continue;
    const glm::mat4 normal = glm::inverseTranspose(e.world);
    glUniformMatrix4fv(at(program_, "u_model"), 1, GL_FALSE, glm::value_ptr(e.world));
    glUniformMatrix4fv(at(program_, "u_normal_matrix"), 1, GL_FALSE, glm::value_ptr(normal));
    for (const Primitive& p : meshes_[static_cast<std::size_t>(e.mesh)]) {
      glUniform3fv(at(program_, "u_kd"), 1, glm::value_ptr(p.kd));
      glUniform3fv(at(program_, "u_emission"), 1, glm::value_ptr(p.emission));
      glBindVertexArray(p.vao);
      glDrawElements(GL_TRIANGLES, p.index_count, GL_UNSIGNED_INT, nullptr);
    }
  }
  glBindVertexArray(0);
  glUseProgram(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

std::vector<float> HostForwardRenderer::read_color() const {
  std::vector<float> out(std::size_t{width_} * height_ * 4);
  glGetTextureImage(color_, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(out.size() * sizeof(float)), out.data());
  return out;
}

}  // namespace minimal_host
