# Embedding on GL (llvmpipe): a host-fed FrameView against the registry-fed one of the same scene.
brume_add_test_suite(brume_embedding_gl_tests GL
  SOURCES host_frame_view_gl_test.cpp ${PROJECT_SOURCE_DIR}/sandbox/minimal_host/host_world.cpp
  DEPS Brume::brume)
target_include_directories(brume_embedding_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/render
  ${PROJECT_SOURCE_DIR}/sandbox/minimal_host)
