// Helpers shared by the RHI null-device tests: byte views; code_of and error-code tests (rhi_error_cases.hpp).
#pragma once

#include <catch2/catch.hpp>
#include <cstring>
#include <span>
#include <vector>

#include "brume/rhi/errors.hpp"
#include "rhi_error_cases.hpp"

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

}  // namespace brume::rhi::test
