// GL enums for RHI formats, targets, samplers, blend and compare modes (one table, shared by the GL device's files).
#pragma once

#include <glad/gl.h>

#include "brume/rhi/types.hpp"

namespace brume::rhi::gl {

struct GlFormat {
  GLenum internal = 0;
  GLenum format = 0;  // pixel transfer format
  GLenum type = 0;    // pixel transfer type
};

inline GlFormat gl_format(Format f) {
  switch (f) {
    case Format::r8: return {GL_R8, GL_RED, GL_UNSIGNED_BYTE};
    case Format::rg8: return {GL_RG8, GL_RG, GL_UNSIGNED_BYTE};
    case Format::rgba8: return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE};
    case Format::r16f: return {GL_R16F, GL_RED, GL_HALF_FLOAT};
    case Format::rg16f: return {GL_RG16F, GL_RG, GL_HALF_FLOAT};
    case Format::rgba16f: return {GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT};
    case Format::r32f: return {GL_R32F, GL_RED, GL_FLOAT};
    case Format::rg32f: return {GL_RG32F, GL_RG, GL_FLOAT};
    case Format::rgba32f: return {GL_RGBA32F, GL_RGBA, GL_FLOAT};
    case Format::r32ui: return {GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT};
    case Format::depth24: return {GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_FLOAT};
    case Format::depth32f: return {GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT};
    case Format::undefined: break;
  }
  return {};
}

inline GLenum gl_target(TextureType t) {
  switch (t) {
    case TextureType::tex2d: return GL_TEXTURE_2D;
    case TextureType::tex2d_array: return GL_TEXTURE_2D_ARRAY;
    case TextureType::tex3d: return GL_TEXTURE_3D;
    case TextureType::cube: return GL_TEXTURE_CUBE_MAP;
  }
  return GL_TEXTURE_2D;
}

inline GLenum gl_compare(CompareOp op) {
  switch (op) {
    case CompareOp::less: return GL_LESS;
    case CompareOp::less_equal: return GL_LEQUAL;
    case CompareOp::greater: return GL_GREATER;
    case CompareOp::greater_equal: return GL_GEQUAL;
    case CompareOp::equal: return GL_EQUAL;
    case CompareOp::not_equal: return GL_NOTEQUAL;
    case CompareOp::always: return GL_ALWAYS;
    case CompareOp::never: return GL_NEVER;
  }
  return GL_LESS;
}

inline GLenum gl_wrap(Wrap w) {
  switch (w) {
    case Wrap::clamp_to_edge: return GL_CLAMP_TO_EDGE;
    case Wrap::repeat: return GL_REPEAT;
    case Wrap::mirrored_repeat: return GL_MIRRORED_REPEAT;
  }
  return GL_CLAMP_TO_EDGE;
}

inline GLenum gl_min_filter(Filter min, MipFilter mip) {
  const bool lin = min == Filter::linear;
  switch (mip) {
    case MipFilter::none: return lin ? GL_LINEAR : GL_NEAREST;
    case MipFilter::nearest: return lin ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_NEAREST;
    case MipFilter::linear: return lin ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_LINEAR;
  }
  return GL_LINEAR;
}

inline GLenum gl_primitive(Primitive p) {
  switch (p) {
    case Primitive::triangles: return GL_TRIANGLES;
    case Primitive::triangle_strip: return GL_TRIANGLE_STRIP;
    case Primitive::lines: return GL_LINES;
    case Primitive::line_strip: return GL_LINE_STRIP;
    case Primitive::points: return GL_POINTS;
  }
  return GL_TRIANGLES;
}

// Components, GL type, normalized, integer.
struct GlVertexFormat {
  GLint size = 0;
  GLenum type = 0;
  bool normalized = false;
  bool integer = false;
};
inline GlVertexFormat gl_vertex_format(VertexFormat f) {
  switch (f) {
    case VertexFormat::float1: return {1, GL_FLOAT, false, false};
    case VertexFormat::float2: return {2, GL_FLOAT, false, false};
    case VertexFormat::float3: return {3, GL_FLOAT, false, false};
    case VertexFormat::float4: return {4, GL_FLOAT, false, false};
    case VertexFormat::uint1: return {1, GL_UNSIGNED_INT, false, true};
    case VertexFormat::uint2: return {2, GL_UNSIGNED_INT, false, true};
    case VertexFormat::uint3: return {3, GL_UNSIGNED_INT, false, true};
    case VertexFormat::uint4: return {4, GL_UNSIGNED_INT, false, true};
    case VertexFormat::unorm8x4: return {4, GL_UNSIGNED_BYTE, true, false};
    case VertexFormat::none: break;
  }
  return {};
}

inline GLbitfield gl_barrier_bits(BarrierFlags f) {
  GLbitfield b = 0;
  if (has(f, BarrierFlags::storage_buffer)) b |= GL_SHADER_STORAGE_BARRIER_BIT;
  if (has(f, BarrierFlags::image)) b |= GL_SHADER_IMAGE_ACCESS_BARRIER_BIT;
  if (has(f, BarrierFlags::texture_fetch)) b |= GL_TEXTURE_FETCH_BARRIER_BIT;
  if (has(f, BarrierFlags::uniform)) b |= GL_UNIFORM_BARRIER_BIT;
  if (has(f, BarrierFlags::vertex_index)) b |= GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT | GL_ELEMENT_ARRAY_BARRIER_BIT;
  if (has(f, BarrierFlags::framebuffer)) b |= GL_FRAMEBUFFER_BARRIER_BIT;
  if (has(f, BarrierFlags::transfer))
    b |= GL_BUFFER_UPDATE_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT | GL_PIXEL_BUFFER_BARRIER_BIT;
  return b;
}

}  // namespace brume::rhi::gl
