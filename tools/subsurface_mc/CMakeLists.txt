# brume_subsurface_mc: a Monte Carlo random walk of subsurface transport (slab and sphere), the
# ground truth the subsurface techniques (translucent_brdf, sslpv) compare against. Tools and tests only.
brume_add_library(brume_subsurface_mc
  SOURCES src/random_walk.cpp src/albedo_problem.cpp
  DEPS brume_base brume_math Threads::Threads)

# The shared subsurface ground-truth cases (materials from the translucent presets, sphere, slab)
# and the tools over them: brume-subsurface-mc writes the Monte Carlo references
# (docs/subsurface/mc_reference.*), brume-subsurface-compare runs SSLPV and BRDF-SSS on the null
# device against them (docs/subsurface/compare.*).
if(TARGET brume_translucent_brdf)
  add_library(brume_subsurface_cases INTERFACE)
  target_include_directories(brume_subsurface_cases INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(brume_subsurface_cases INTERFACE brume_subsurface_mc brume_translucent_brdf nlohmann_json::nlohmann_json)
  brume_add_executable(brume-subsurface-mc SOURCES src/subsurface_mc_main.cpp DEPS brume_subsurface_cases)
endif()
if(TARGET brume_translucent_brdf_passes AND TARGET brume_sslpv_passes)
  # Tools and tests only: not installed.
  add_library(brume_subsurface_compare STATIC src/subsurface_frame.cpp src/subsurface_metrics.cpp)
  target_link_libraries(brume_subsurface_compare PUBLIC brume_subsurface_cases brume_sslpv_passes
    brume_translucent_brdf_passes brume_render brume_rhi_null brume_scene brume_jobs brume_ecs)
  brume_set_warnings(brume_subsurface_compare)
  brume_apply_sanitizers(brume_subsurface_compare)
  brume_add_executable(brume-subsurface-compare SOURCES src/subsurface_compare_main.cpp DEPS brume_subsurface_compare)
endif()
