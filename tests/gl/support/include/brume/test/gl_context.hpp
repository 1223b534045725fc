// The headless GL context a GL test runs in, made by the GL suites' main before any test case.
#pragma once

#include "brume/rhi/gl/headless_context.hpp"

namespace brume::test {

// The process's context, current on the test thread. Never null inside a test case.
gl::HeadlessContext& gl_context();

}  // namespace brume::test
