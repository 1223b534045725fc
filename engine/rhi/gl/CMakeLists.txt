# OpenGL 4.5 core backend. Only this target (and GL tests) sees glad; modules link brume_rhi, never this.
brume_add_library(brume_rhi_gl
  SOURCES src/egl_headless_context.cpp src/gl_debug_output.cpp src/gl_device.cpp src/gl_submit.cpp
          src/gl_shader_log.cpp src/glfw_window.cpp src/gl_texture_import.cpp
  DEPS brume_base brume_rhi
  PRIVATE_DEPS brume_glad OpenGL::EGL glfw)
