# brume_translucent_brdf: technique 5 (BRDF-based subsurface scattering, Wang et al. 2012), its CPU
# core: Jensen's dipole and its sampler, the material presets, a double reference of each term of
# Eq. 4. The frame passes build on it in their own library.
brume_add_library(brume_translucent_brdf
  SOURCES src/dipole.cpp src/dipole_sample_pattern.cpp src/dipole_plane_gather.cpp
    src/brdf_sss_terms.cpp src/cube_light_box.cpp
  DEPS brume_math brume_base brume_scene)

# The module's frame passes (TranslucentBrdfModule: irradiance, single, multiple, thickness, transmission, compose), GLSL and
# their CPU kernels, a library of its own so the CPU core stays free of the render layer.
if(TARGET brume_render)
  brume_add_library(brume_translucent_brdf_passes
    SOURCES src/translucent_brdf_module.cpp src/translucent_brdf_kernels.cpp src/translucent_brdf_passes.cpp
    src/translucent_brdf_passes_graph.cpp src/translucent_brdf_thickness_pass.cpp
    DEPS brume_translucent_brdf brume_render brume_scene brume_ecs)
  # translucent_brdf_constants.h is included by C++ and GLSL alike.
  target_include_directories(brume_translucent_brdf_passes PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/shaders>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  install(FILES shaders/translucent_brdf_constants.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  # shadow_sampling.hpp: the core's C++ twin of shadow_common.glsl, which the CPU kernels call.
  target_include_directories(brume_translucent_brdf_passes PRIVATE ${PROJECT_SOURCE_DIR}/engine/render/src)
  brume_add_shaders(brume_translucent_brdf_passes NAMESPACE brume::translucent_brdf::shaders
    HEADER brume/translucent_brdf/translucent_brdf_passes_shaders.hpp
    FILES shaders/translucent_brdf_irradiance.frag shaders/translucent_brdf_single.frag
    shaders/translucent_brdf_multiple.frag shaders/translucent_brdf_transmission.frag shaders/translucent_brdf_compose.frag
    INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
  # translucent-brdf-thickness draws with the core's depth-only vertex stage (its CPU twin is the core's too).
  brume_add_shaders(brume_translucent_brdf_passes NAMESPACE brume::translucent_brdf::thickness_shaders
    HEADER brume/translucent_brdf/translucent_brdf_thickness_shaders.hpp
    FILES ${PROJECT_SOURCE_DIR}/engine/render/shaders/shadow_depth.vert)
endif()

# The dipole subcommand of brume-reference (the dispatcher is tools/reference).
add_library(brume_translucent_brdf_reference STATIC tools/dipole_reference.cpp)
target_include_directories(brume_translucent_brdf_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(brume_translucent_brdf_reference PUBLIC brume_translucent_brdf nlohmann_json::nlohmann_json)
brume_set_warnings(brume_translucent_brdf_reference)
brume_apply_sanitizers(brume_translucent_brdf_reference)

if(BRUME_BUILD_TESTS)
  # Every material, channel and radius of the reference file: the closed forms agree with it to
  # ~1e-12 (tests/unit/translucent_brdf); 1e-9 leaves room for the JSON round trip of the inputs.
  add_test(NAME translucent_brdf/brume-reference/dipole COMMAND ${Python3_EXECUTABLE}
    ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_dipole_reference.py --tool $<TARGET_FILE:brume-reference>
    --ref ${PROJECT_SOURCE_DIR}/tests/data/reference/dipole.json --rel 1e-9)
  add_test(NAME translucent_brdf/brume-reference/bad-input COMMAND ${Python3_EXECUTABLE}
    ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_dipole_errors.py --tool $<TARGET_FILE:brume-reference>)
  set_tests_properties(translucent_brdf/brume-reference/dipole translucent_brdf/brume-reference/bad-input
    PROPERTIES LABELS null)
endif()

# brume-translucent-energy-report: regenerates docs/translucent_brdf/energy_vs_samples.{md,png}.
brume_add_executable(brume-translucent-energy-report SOURCES tools/energy_report_main.cpp
  DEPS brume_translucent_brdf brume_figure_kit)

# The subsurface random walk lives in tools/ so that every subsurface technique can share it.
if(NOT TARGET brume_subsurface_mc)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tools/subsurface_mc ${CMAKE_BINARY_DIR}/tools/subsurface_mc)
endif()

# brume-translucent-random-walk-report: regenerates docs/translucent_brdf/random_walk_vs_dipole.md.
brume_add_executable(brume-translucent-random-walk-report SOURCES tools/random_walk_report_main.cpp
  DEPS brume_translucent_brdf brume_subsurface_mc)

# brume-translucent-brdf-figures OUT_DIR: the docs/translucent_brdf/*.png contact sheets (GL, headless),
# the translucent scene beside SSLPV's.
if(TARGET brume_translucent_brdf_passes AND TARGET brume_rhi_gl AND TARGET brume_sslpv_passes)
  brume_add_executable(brume-translucent-brdf-figures SOURCES tools/translucent_brdf_passes_figures_main.cpp
    tools/figure_frame.cpp
    DEPS brume_translucent_brdf_passes brume_sslpv_passes brume_render brume_rhi_gl brume_scene brume_jobs brume_figure_kit)
endif()
