// Helpers of the GL RHI tests: a GL device for the suite's context, typed readbacks, code_of and error-code tests.
#pragma once

#include <catch2/catch.hpp>
#include <cstring>
#include <memory>
#include <span>
#include <vector>

#include "brume/rhi/gl/gl_device.hpp"
#include "../../unit/rhi/rhi_error_cases.hpp"

namespace brume::rhi::test {

inline std::unique_ptr<Device> make_gl_device() {
  auto r = create_gl_device();
  if (!r.ok()) FAIL("create_gl_device: " << r.error().message);
  return std::move(r).value();
}

template <class T>
std::vector<T> as_vector(const Result<std::vector<std::byte>>& r) {
  if (!r.ok()) FAIL("readback failed: " << r.error().message);
  std::vector<T> out(r.value().size() / sizeof(T));
  std::memcpy(out.data(), r.value().data(), out.size() * sizeof(T));
  return out;
}

template <class T>
std::span<const std::byte> bytes_of(const std::vector<T>& v) {
  return std::as_bytes(std::span<const T>(v));
}

template <class T>
T must(Result<T> r) {
  if (!r.ok()) FAIL(r.error().message);
  return std::move(r).value();
}

inline void must_submit(Device& dev, const CommandList& cl) {
  const Status s = dev.submit(cl);
  if (!s.ok()) FAIL(s.error().message);
}

}  // namespace brume::rhi::test
