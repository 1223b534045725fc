// Helpers shared by the RHI null-device tests: byte views and "this call failed with exactly that code".
#pragma once

#include <catch2/catch.hpp>
#include <cstring>
#include <span>
#include <vector>

#include "brume/rhi/errors.hpp"

namespace brume::rhi::test {

template <class T>
std::span<const std::byte> bytes_of(const std::vector<T>& v) {
  return std::as_bytes(std::span<const T>(v));
}

template <class T>
std::vector<T> as_vector(const std::vector<std::byte>& b) {
  std::vector<T> out(b.size() / sizeof(T));
  std::memcpy(out.data(), b.data(), out.size() * sizeof(T));
  return out;
}

// The error's code, for CHECK(code_of(r) == ErrorCode::x); ErrorCode{0} when r succeeded.
template <class R>
ErrorCode code_of(const R& r) {
  if (r.ok()) return ErrorCode{0};
  INFO("message: " << r.error().message);
  return error_code(r.error());
}

}  // namespace brume::rhi::test

namespace Catch {
template <>
struct StringMaker<brume::rhi::ErrorCode> {
  static std::string convert(brume::rhi::ErrorCode c) { return std::string(brume::rhi::to_string(c)); }
};
}  // namespace Catch
