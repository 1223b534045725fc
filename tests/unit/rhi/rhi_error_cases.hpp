// Catalogue coverage derived from the tests themselves.
//
// A test of an error code is written BRUME_RHI_ERROR_TEST(code, "name", "[tags]") { ... }: it is a
// Catch2 test case and also registers its body under the code. The coverage test of a suite runs
// every registered body again while recording each code that code_of() observes, and requires that
// every catalogue code (from the X-macro, through all_error_codes()) was observed by a body
// registered for it. Adding a code without a test that produces it fails that test.
#pragma once

#include <catch2/catch.hpp>
#include <string_view>
#include <vector>

#include "brume/rhi/errors.hpp"

namespace brume::rhi::test {

struct ErrorCase {
  ErrorCode code;
  std::string_view name;
  void (*body)();
};

inline std::vector<ErrorCase>& error_cases() {
  static std::vector<ErrorCase> cases;
  return cases;
}
inline bool register_error_case(const ErrorCase& c) {
  error_cases().push_back(c);
  return true;
}

// Where code_of() reports what it saw; nullptr outside a coverage run.
inline std::vector<ErrorCode>*& observed_codes() {
  static std::vector<ErrorCode>* sink = nullptr;
  return sink;
}
inline void observe(ErrorCode c) {
  if (observed_codes() != nullptr) observed_codes()->push_back(c);
}

// The error's code, for CHECK(code_of(r) == ErrorCode::x); ErrorCode{0} when r succeeded.
template <class R>
ErrorCode code_of(const R& r) {
  if (r.ok()) return ErrorCode{0};
  INFO("message: " << r.error().message);
  const ErrorCode c = error_code(r.error());
  observe(c);
  return c;
}

// Runs every body registered for `code`; returns whether any exists and whether one produced it.
struct CoverageResult {
  bool registered = false;
  bool produced = false;
};
inline CoverageResult run_error_cases(ErrorCode code) {
  CoverageResult r;
  for (const ErrorCase& c : error_cases()) {
    if (c.code != code) continue;
    r.registered = true;
    std::vector<ErrorCode> seen;
    observed_codes() = &seen;
    c.body();
    observed_codes() = nullptr;
    for (ErrorCode s : seen) r.produced = r.produced || s == code;
  }
  return r;
}

// Produced only by the GL backend: the GL suite's coverage test runs them.
inline bool produced_by_gl_only(ErrorCode c) {
  return c == ErrorCode::shader_compile || c == ErrorCode::shader_link || c == ErrorCode::gl_context ||
         c == ErrorCode::texture_import;
}
// A driver failure on validated input: no portable way to provoke one.
inline bool unprovokable(ErrorCode c) { return c == ErrorCode::gl_backend; }

}  // namespace brume::rhi::test

namespace Catch {
template <>
struct StringMaker<brume::rhi::ErrorCode> {
  static std::string convert(brume::rhi::ErrorCode c) { return std::string(brume::rhi::to_string(c)); }
};
}  // namespace Catch

#define BRUME_RHI_ERROR_CASE_CAT2(a, b) a##b
#define BRUME_RHI_ERROR_CASE_CAT(a, b) BRUME_RHI_ERROR_CASE_CAT2(a, b)
#define BRUME_RHI_ERROR_TEST_IMPL(fn, code, name, tags)                                                \
  static void fn();                                                                                    \
  [[maybe_unused]] static const bool BRUME_RHI_ERROR_CASE_CAT(fn, _registered) =                       \
      ::brume::rhi::test::register_error_case({::brume::rhi::ErrorCode::code, name, &fn});             \
  TEST_CASE(name, tags) { fn(); }                                                                      \
  static void fn()
#define BRUME_RHI_ERROR_TEST(code, name, tags) \
  BRUME_RHI_ERROR_TEST_IMPL(BRUME_RHI_ERROR_CASE_CAT(brume_rhi_error_case_, __LINE__), code, name, tags)
