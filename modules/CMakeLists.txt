# Technique modules: each depends on engine/render, graph, rhi (interface), math and base, never on another module.
foreach(m airlight light_volumes sslpv clouds translucent_brdf)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()

# The airlight module's frame-graph side (AirlightModule, airlight-surface, airlight-resolve, airlight-raymarch), a
# library of its own so the CPU reference (brume_airlight: math, tables, GLSL sources) stays free of
# the render layer for tools and tests that only need the physics.
if(TARGET brume_airlight AND TARGET brume_render)
  brume_add_library(brume_airlight_passes
    SOURCES airlight/src/airlight_module.cpp airlight/src/airlight_resolve_kernel.cpp
    DEPS brume_airlight brume_render brume_scene brume_jobs)
  brume_add_shaders(brume_airlight_passes NAMESPACE brume::airlight::shaders
    HEADER brume/airlight/airlight_passes_shaders.hpp
    FILES airlight/shaders/airlight_pass_inputs.glsl airlight/shaders/airlight_inscatter_cull.glsl
    airlight/shaders/airlight_surface.frag airlight/shaders/airlight_resolve.frag
    airlight/shaders/airlight_raymarch.frag
    INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/airlight/shaders)
endif()
# Public airlight headers include the constants shared with GLSL: install them beside the headers.
if(TARGET brume_airlight)
  install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/airlight/shaders/airlight_constants.h
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()

# brume-reference, the dispatcher over every module's reference subcommand (after the modules, so it
# sees which subcommand libraries exist).
add_subdirectory(${PROJECT_SOURCE_DIR}/tools/reference ${CMAKE_BINARY_DIR}/tools/reference)
