// Smoke test of the headless GL path: a compute shader writes i*i+7 into an SSBO; the readback must be exact.
#include <glad/gl.h>

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "brume/test/gl_context.hpp"

namespace {

GLuint compile_compute(const char* src) {
  GLuint sh = glCreateShader(GL_COMPUTE_SHADER);
  glShaderSource(sh, 1, &src, nullptr);
  glCompileShader(sh);
  GLint ok = 0;
  glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(sh, sizeof log, nullptr, log);
    FAIL("compute shader did not compile: " << log);
  }
  GLuint prog = glCreateProgram();
  glAttachShader(prog, sh);
  glLinkProgram(prog);
  glDeleteShader(sh);
  glGetProgramiv(prog, GL_LINK_STATUS, &ok);
  REQUIRE(ok == GL_TRUE);
  return prog;
}

}  // namespace

TEST_CASE("A GL 4.5 core context exists and reports its version", "[gl]") {
  GLint major = 0, minor = 0, mask = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  INFO("GL_RENDERER " << brume::test::gl_context().renderer());
  CHECK(major * 10 + minor >= 45);
  CHECK((mask & GL_CONTEXT_CORE_PROFILE_BIT) != 0);
}

TEST_CASE("A compute shader's integer results read back exactly", "[gl]") {
  // Integer arithmetic has one right answer, so the comparison is exact (no tolerance).
  const char* src = R"(#version 450 core
layout(local_size_x = 64) in;
layout(std430, binding = 0) buffer Out { uint values[]; };
void main() { uint i = gl_GlobalInvocationID.x; values[i] = i * i + 7u; })";
  const GLuint prog = compile_compute(src);
  constexpr GLuint kCount = 4096;
  GLuint buf = 0;
  glCreateBuffers(1, &buf);
  glNamedBufferStorage(buf, kCount * sizeof(GLuint), nullptr, GL_MAP_READ_BIT);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buf);
  glUseProgram(prog);
  glDispatchCompute(kCount / 64, 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  std::vector<GLuint> out(kCount, 0);
  glGetNamedBufferSubData(buf, 0, kCount * sizeof(GLuint), out.data());
  std::size_t mismatches = 0;
  for (GLuint i = 0; i < kCount; ++i) mismatches += out[i] != i * i + 7u;
  CHECK(mismatches == 0);
  CHECK(out[4095] == 4095u * 4095u + 7u);
  glDeleteBuffers(1, &buf);
  glDeleteProgram(prog);
}
