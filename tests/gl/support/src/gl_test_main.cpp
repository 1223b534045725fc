// Main of every GL suite: makes the headless context, runs Catch2, then fails on any KHR_debug error.
//
// Without a context a suite exits 77, which ctest reports as skipped with the reason in the
// output; with CI=true the same situation is a failure, so CI can never pass by skipping GL.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "brume/rhi/gl/debug_output.hpp"
#include "brume/test/gl_context.hpp"

namespace brume::test {
namespace {
std::unique_ptr<gl::HeadlessContext> g_context;
}
gl::HeadlessContext& gl_context() { return *g_context; }
}  // namespace brume::test

namespace {
bool is_listing(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], "--list", 6) == 0 || std::strcmp(argv[i], "-l") == 0 ||
        std::strcmp(argv[i], "-h") == 0 || std::strcmp(argv[i], "--help") == 0)
      return true;
  return false;
}
}  // namespace

int main(int argc, char** argv) {
  Catch::Session session;
  if (is_listing(argc, argv)) return session.run(argc, argv);  // test discovery needs no context

  auto ctx = brume::gl::HeadlessContext::create();
  if (!ctx) {
    const char* ci = std::getenv("CI");
    if (ci != nullptr && std::strcmp(ci, "true") == 0) {
      std::cerr << "FAILED: CI=true and no OpenGL 4.5 core context: " << ctx.error().message << "\n";
      return 1;
    }
    std::cout << "SKIPPED: no OpenGL 4.5 core context: " << ctx.error().message << "\n";
    return 77;
  }
  brume::test::g_context = std::move(ctx).value();
  std::cout << "GL: " << brume::test::g_context->renderer() << " | " << brume::test::g_context->version()
            << " | EGL " << brume::test::g_context->platform() << "\n";

  const int rc = session.run(argc, argv);
  if (brume::gl::debug_error_count() != 0) {
    std::cerr << "FAILED: " << brume::gl::debug_error_count() << " GL error message(s) through KHR_debug:\n";
    for (const auto& m : brume::gl::debug_error_messages()) std::cerr << "  " << m << "\n";
    return rc != 0 ? rc : 1;
  }
  brume::test::g_context.reset();
  return rc;
}
