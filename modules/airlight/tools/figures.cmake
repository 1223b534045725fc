# brume-airlight-figures: the airlight figures of docs/airlight/ rendered through the frame renderer
# (needs a GL 4.5 context: headless EGL where there is no display). `figures-airlight` runs it into
# docs/airlight/ and is part of the top-level `figures` target.
if(TARGET brume_rhi_gl AND TARGET brume_render AND TARGET brume_scene AND TARGET brume_figure_kit)
  brume_add_executable(brume-airlight-figures
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/figures_main.cpp
    DEPS brume_airlight_passes brume_render brume_reference_kit brume_scene brume_jobs brume_figure_kit)
  add_custom_target(figures-airlight
    COMMAND brume-airlight-figures ${PROJECT_SOURCE_DIR}/docs/airlight
    COMMENT "Airlight figures into docs/airlight/" VERBATIM)
  if(TARGET figures)
    add_dependencies(figures figures-airlight)
  endif()
endif()

# brume-airlight-table-error: the measured table errors of modules/airlight/README.md (CPU only).
brume_add_executable(brume-airlight-table-error SOURCES ${CMAKE_CURRENT_LIST_DIR}/table_error_main.cpp
  DEPS brume_airlight)
