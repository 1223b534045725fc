# brume_airlight: analytic anisotropic airlight (Hong et al. 2007): CPU reference, H/J tables, shared GLSL.
set(_airlight_sources
  src/airlight_params.cpp src/airlight_exact.cpp src/h_table.cpp src/j_table.cpp src/airlight_tabulated.cpp
  src/surface_radiance.cpp src/airlight_pixel.cpp src/airlight_shader_sources.cpp
  src/airlight_tables.cpp)
if(TARGET brume_jobs)
  set(_airlight_jobs brume_jobs)
else()
  set(_airlight_jobs)
endif()
brume_add_library(brume_airlight
  SOURCES ${_airlight_sources}
  DEPS brume_math brume_base ${_airlight_jobs})
# airlight_constants.h is included by C++ and GLSL alike.
target_include_directories(brume_airlight PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/shaders>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/brume/airlight/shaders>)
install(FILES shaders/airlight_constants.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/brume/airlight/shaders)
if(_airlight_jobs)
  target_compile_definitions(brume_airlight PUBLIC BRUME_AIRLIGHT_HAVE_JOBS=1)
endif()
brume_add_shaders(brume_airlight NAMESPACE brume::airlight::shaders HEADER brume/airlight/airlight_shaders.hpp
  FILES shaders/airlight_math.glsl shaders/airlight_eval.comp
  INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/shaders)

# GL evaluation of the same GLSL (tools and GL tests only: the module itself never sees GL).
if(TARGET brume_glad AND TARGET brume_rhi_gl)
  add_library(brume_airlight_gl_eval STATIC tools/airlight_gl_eval.cpp)
  target_include_directories(brume_airlight_gl_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
  target_link_libraries(brume_airlight_gl_eval PUBLIC brume_airlight brume_glad)
  brume_set_warnings(brume_airlight_gl_eval)
  brume_apply_sanitizers(brume_airlight_gl_eval)
endif()

# brume-reference: the reference tool (CPU always; --path gl where the GL backend is built).
brume_add_executable(brume-reference SOURCES tools/brume_reference_main.cpp
  DEPS brume_airlight nlohmann_json::nlohmann_json)
if(TARGET brume_airlight_gl_eval)
  target_link_libraries(brume-reference PRIVATE brume_airlight_gl_eval brume_rhi_gl)
  target_compile_definitions(brume-reference PRIVATE BRUME_REFERENCE_WITH_GL=1)
endif()
if(BRUME_BUILD_TESTS)
  set(_airlight_ref ${PROJECT_SOURCE_DIR}/tests/data/reference/airlight_point_light.json)
  set(_airlight_check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_reference_output.py
    --tool $<TARGET_FILE:brume-reference> --ref ${_airlight_ref})
  # cpu: the double reference agrees with the file to 1e-8 (see tests/unit/airlight); tables/gl: the
  # issue's 0.5%.
  add_test(NAME airlight/brume-reference/cpu COMMAND ${_airlight_check} --rel 1e-8 -- --phase exact --path cpu)
  add_test(NAME airlight/brume-reference/tables COMMAND ${_airlight_check} --rel 5e-3 -- --phase exact --path tables)
  set_tests_properties(airlight/brume-reference/cpu airlight/brume-reference/tables PROPERTIES LABELS null)
  if(TARGET brume_airlight_gl_eval)
    add_test(NAME airlight/brume-reference/gl COMMAND ${_airlight_check} --rel 5e-3 -- --phase exact --path gl)
    set_tests_properties(airlight/brume-reference/gl PROPERTIES LABELS gl)
  endif()
endif()

# brume-airlight-legendre-report: regenerates docs/airlight/legendre_error.{md,png}.
brume_add_executable(brume-airlight-legendre-report SOURCES tools/legendre_error_main.cpp
  DEPS brume_airlight nlohmann_json::nlohmann_json PkgConfig::STB)
