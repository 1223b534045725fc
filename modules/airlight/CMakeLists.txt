# brume_airlight: analytic anisotropic airlight (Hong et al. 2007): CPU reference, H/J tables, shared GLSL.
set(_airlight_sources
  src/airlight_params.cpp src/airlight_exact.cpp src/h_table.cpp src/j_table.cpp src/airlight_tabulated.cpp
  src/surface_radiance.cpp src/airlight_pixel.cpp src/airlight_shader_sources.cpp
  src/airlight_tables.cpp src/inscatter_cull.cpp)
# Table builds run through jobs::ParallelFor (serial when given none).
brume_add_library(brume_airlight
  SOURCES ${_airlight_sources}
  DEPS brume_math brume_base brume_jobs)
# airlight_constants.h is included by C++ and GLSL alike.
target_include_directories(brume_airlight PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/shaders>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/brume/airlight/shaders>)
install(FILES shaders/airlight_constants.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/brume/airlight/shaders)
target_compile_definitions(brume_airlight PUBLIC BRUME_AIRLIGHT_HAVE_JOBS=1)
brume_add_shaders(brume_airlight NAMESPACE brume::airlight::shaders HEADER brume/airlight/airlight_shaders.hpp
  FILES shaders/airlight_math.glsl shaders/airlight_eval.comp
  INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/shaders)

# The device evaluation of airlight_eval.comp over the RHI, for tools and GL tests: GL runs the GLSL,
# the null device its CPU twin. The module itself never sees GL.
add_library(brume_airlight_eval STATIC tools/airlight_eval.cpp)
target_include_directories(brume_airlight_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(brume_airlight_eval PUBLIC brume_airlight brume_render brume_rhi)
brume_set_warnings(brume_airlight_eval)
brume_apply_sanitizers(brume_airlight_eval)

# The airlight subcommand of brume-reference (the dispatcher is tools/reference).
add_library(brume_airlight_reference STATIC tools/airlight_reference.cpp)
target_include_directories(brume_airlight_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(brume_airlight_reference PUBLIC brume_airlight_eval brume_reference_kit brume_jobs
  nlohmann_json::nlohmann_json)
brume_set_warnings(brume_airlight_reference)
brume_apply_sanitizers(brume_airlight_reference)

if(BRUME_BUILD_TESTS)
  set(_airlight_ref ${PROJECT_SOURCE_DIR}/tests/data/reference/airlight_point_light.json)
  set(_airlight_check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_reference_output.py
    --tool $<TARGET_FILE:brume-reference> --ref ${_airlight_ref})
  # cpu: the double reference agrees with the file to 1e-8 (see tests/unit/airlight); the float paths
  # (tables, the null device's twin, GL) within 0.5%, the accuracy the tables are built for.
  add_test(NAME airlight/brume-reference/cpu COMMAND ${_airlight_check} --rel 1e-8 -- --phase exact --path cpu)
  add_test(NAME airlight/brume-reference/tables COMMAND ${_airlight_check} --rel 5e-3 -- --phase exact --path tables)
  add_test(NAME airlight/brume-reference/null COMMAND ${_airlight_check} --rel 5e-3 -- --phase exact --path null)
  # gamma one ulp past pi is the same ray as gamma = pi (clamped, not rejected).
  add_test(NAME airlight/brume-reference/gamma-clamp COMMAND ${Python3_EXECUTABLE}
    ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_same_la.py --tool $<TARGET_FILE:brume-reference>
    --cases ${PROJECT_SOURCE_DIR}/tests/data/airlight/gamma_past_pi.json -- --phase exact --path cpu)
  set_tests_properties(airlight/brume-reference/cpu airlight/brume-reference/tables airlight/brume-reference/null
    airlight/brume-reference/gamma-clamp PROPERTIES LABELS null)
  if(TARGET brume_rhi_gl)
    add_test(NAME airlight/brume-reference/gl COMMAND ${_airlight_check} --rel 5e-3 -- --phase exact --path gl)
    set_tests_properties(airlight/brume-reference/gl PROPERTIES LABELS gl)
  endif()
endif()

# brume-airlight-legendre-report: regenerates docs/airlight/legendre_error.{md,png}.
brume_add_executable(brume-airlight-legendre-report SOURCES tools/legendre_error_main.cpp
  DEPS brume_airlight nlohmann_json::nlohmann_json PkgConfig::STB)

# brume-airlight-figures and the `figures-airlight` step of `figures`.
include(${CMAKE_CURRENT_SOURCE_DIR}/tools/figures.cmake)
