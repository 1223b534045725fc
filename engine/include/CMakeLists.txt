# Brume::brume: one target for a host engine, over the per-library targets (which stay linkable one
# by one), with the one header brume/brume.hpp. Added after the modules, whose targets it names.
add_library(brume_umbrella INTERFACE)
add_library(Brume::brume ALIAS brume_umbrella)
set_target_properties(brume_umbrella PROPERTIES EXPORT_NAME brume)
# The installed include directory comes from BrumeInstall's INCLUDES DESTINATION.
target_include_directories(brume_umbrella INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_compile_features(brume_umbrella INTERFACE cxx_std_20)
set(_brume_umbrella_deps brume_base brume_jobs brume_ecs brume_scene brume_scene_ecs brume_render brume_rhi brume_rhi_null
  brume_airlight_passes brume_light_volumes_passes brume_sslpv_passes brume_clouds_passes brume_translucent_brdf_passes)
foreach(_t IN LISTS _brume_umbrella_deps)
  if(NOT TARGET ${_t})
    message(FATAL_ERROR "Brume::brume: target ${_t} is not defined (engine/include is added after the modules)")
  endif()
endforeach()
target_link_libraries(brume_umbrella INTERFACE ${_brume_umbrella_deps})
if(BRUME_WITH_GL)
  target_link_libraries(brume_umbrella INTERFACE brume_rhi_gl)
  target_compile_definitions(brume_umbrella INTERFACE BRUME_WITH_GL=1)
endif()
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/brume/brume.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/brume)
set_property(GLOBAL APPEND PROPERTY BRUME_EXPORTED_TARGETS brume_umbrella)
