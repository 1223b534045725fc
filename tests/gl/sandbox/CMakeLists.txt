# The sandbox as a user runs it: headless capture (images, report, plot) and the window under Xvfb.
if(TARGET brume-sandbox)
  brume_add_test_suite(brume_sandbox_gl_tests GL SOURCES sandbox_capture_test.cpp
    DEPS PkgConfig::STB nlohmann_json::nlohmann_json)
  target_compile_definitions(brume_sandbox_gl_tests PRIVATE
    BRUME_SANDBOX_EXE="$<TARGET_FILE:brume-sandbox>" BRUME_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
  add_dependencies(brume_sandbox_gl_tests brume-sandbox)

  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    # The windowed mode with its UI: opens, renders 60 frames, exits 0, and the last frame (UI
    # included) is read back so the check below can tell it is not blank.
    add_test(NAME sandbox/window_xvfb_60_frames
      COMMAND ${XVFB_RUN} -a -s "-screen 0 800x600x24" $<TARGET_FILE:brume-sandbox>
              --scene pavilion --frames 60 --size 320x180 --out ${CMAKE_CURRENT_BINARY_DIR}/work/window)
    set_tests_properties(sandbox/window_xvfb_60_frames PROPERTIES LABELS "gl;slow" TIMEOUT 300)
  endif()
endif()
