# Embedding on GL (llvmpipe): a host-fed FrameView against the registry-fed one of the same scene.
brume_add_test_suite(brume_embedding_gl_tests GL
  SOURCES host_frame_view_gl_test.cpp ${PROJECT_SOURCE_DIR}/sandbox/minimal_host/host_world.cpp
  DEPS Brume::brume)
target_include_directories(brume_embedding_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/render
  ${PROJECT_SOURCE_DIR}/sandbox/minimal_host)
# Host-target mode on GL: the whole frame's own inputs handed back, and a host's own forward renderer plus Brume's fog.
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
brume_add_test_suite(brume_host_targets_gl_tests GL
  SOURCES host_targets_gl_test.cpp ${PROJECT_SOURCE_DIR}/sandbox/minimal_host/host_world.cpp
    ${PROJECT_SOURCE_DIR}/sandbox/minimal_host/host_forward_renderer.cpp
  DEPS Brume::brume OpenGL::OpenGL)
target_include_directories(brume_host_targets_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/render
  ${PROJECT_SOURCE_DIR}/sandbox/minimal_host)
