# brume-reference: one dispatcher over every technique's reference subcommand, and the kit those subcommands share.
# Added from modules/CMakeLists.txt after the modules, so `if(TARGET ...)` sees their libraries.

# brume_reference_kit: opens the device a reference subcommand evaluates on (gl or null) without
# the module seeing a backend. Not installed: tools only.
add_library(brume_reference_kit STATIC src/reference_device.cpp)
target_include_directories(brume_reference_kit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(brume_reference_kit PUBLIC brume_rhi brume_jobs brume_base PRIVATE brume_rhi_null)
if(TARGET brume_rhi_gl)
  target_link_libraries(brume_reference_kit PRIVATE brume_rhi_gl)
  target_compile_definitions(brume_reference_kit PRIVATE BRUME_REFERENCE_WITH_GL=1)
endif()
brume_set_warnings(brume_reference_kit)
brume_apply_sanitizers(brume_reference_kit)

brume_add_executable(brume-reference SOURCES brume_reference_main.cpp DEPS brume_airlight_reference)
if(TARGET brume_clouds_reference)
  target_link_libraries(brume-reference PRIVATE brume_clouds_reference)
  target_compile_definitions(brume-reference PRIVATE BRUME_REFERENCE_WITH_DIFFUSION=1)
endif()
if(TARGET brume_light_volumes_reference)
  target_link_libraries(brume-reference PRIVATE brume_light_volumes_reference)
  target_compile_definitions(brume-reference PRIVATE BRUME_REFERENCE_WITH_LIGHT_VOLUME=1)
endif()
if(TARGET brume_translucent_brdf_reference)
  target_link_libraries(brume-reference PRIVATE brume_translucent_brdf_reference)
  target_compile_definitions(brume-reference PRIVATE BRUME_REFERENCE_WITH_DIPOLE=1)
endif()
