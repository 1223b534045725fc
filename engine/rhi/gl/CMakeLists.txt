# OpenGL 4.5 core backend. Only this target (and GL tests) sees glad; modules link brume_rhi, never this.
brume_add_library(brume_rhi_gl
  SOURCES src/egl_headless_context.cpp src/gl_debug_output.cpp
  DEPS brume_base
  PRIVATE_DEPS brume_glad OpenGL::EGL)
