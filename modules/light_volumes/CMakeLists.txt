# brume_light_volumes: technique 2 (polygonal light volumes, Billeter et al. 2010), its CPU reference:
# in-scatter over lit intervals, lit intervals from a shadow-map face, a brute-force march.
# It links brume_airlight for the exact-HG airlight along a ray (airlight_exact.hpp) and its
# parameter checks (airlight_params.hpp): math only, never the airlight RenderModule.
brume_add_library(brume_light_volumes
  SOURCES src/lit_interval.cpp src/sun_special_function.cpp src/lit_inscatter.cpp src/directional_inscatter.cpp
    src/shadow_face.cpp src/light_volume_mesh.cpp src/shadow_march.cpp src/light_volume_draw.cpp
  DEPS brume_airlight brume_render brume_math brume_base)

# The frame-graph side (LightVolumesModule: light-volumes-accumulate, light-volumes-compose), a library of its
# own as airlight's passes are: the CPU reference above stays free of pipelines. Its fragment stage
# evaluates F through airlight_math.glsl (brume_airlight's shader directory).
brume_add_library(brume_light_volumes_passes
  SOURCES src/light_volumes_module.cpp src/light_volumes_kernels.cpp
  DEPS brume_light_volumes brume_airlight brume_render brume_scene brume_jobs)
brume_add_shaders(brume_light_volumes_passes NAMESPACE brume::light_volumes::shaders
  HEADER brume/light_volumes/light_volumes_shaders.hpp
  FILES shaders/light_volume_block.glsl shaders/light_volume.vert shaders/light_volume.frag
    shaders/light_volumes_compose.frag shaders/light_volume_march.frag
    shaders/light_volume_wireframe.frag
  INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/shaders ${PROJECT_SOURCE_DIR}/modules/airlight/shaders)

# The ray march's sample count that matches the light volumes' error on the cathedral (GL, headless):
# docs/light_volumes/matched_samples.json is its output.
if(TARGET brume_rhi_gl)
  brume_add_executable(brume-light-volumes-match SOURCES tools/light_volumes_match_main.cpp
    DEPS brume_light_volumes_passes brume_airlight_passes brume_render brume_rhi_gl brume_scene brume_jobs
      nlohmann_json::nlohmann_json)
endif()

# The light-volume subcommand of brume-reference (the dispatcher is tools/reference).
add_library(brume_light_volumes_reference STATIC tools/light_volume_reference.cpp)
target_include_directories(brume_light_volumes_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
# --path tables|null|gl evaluate F through the airlight module's exact-HG table and airlight_eval.comp.
target_link_libraries(brume_light_volumes_reference PUBLIC brume_light_volumes brume_airlight_eval brume_reference_kit
  brume_jobs nlohmann_json::nlohmann_json)
brume_set_warnings(brume_light_volumes_reference)
brume_apply_sanitizers(brume_light_volumes_reference)

if(BRUME_BUILD_TESTS)
  # Every case of lit_intervals.json through the tool, 0.5% relative (1e-9 absolute for tiny values):
  # cpu (double), tables (airlight's float exact-HG table on the CPU), null (airlight_eval.comp's CPU
  # twin), gl (the GLSL on a headless context).
  set(_lv_check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_light_volume_output.py
    --tool $<TARGET_FILE:brume-reference> --ref ${PROJECT_SOURCE_DIR}/tests/data/reference/lit_intervals.json
    --rel 5e-3 --abs 1e-9)
  # And each float path against cpu on 240 seeded random rays, g from -0.5 to 0.9, at the same 0.5%.
  set(_lv_agree ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_paths_agree.py
    --tool $<TARGET_FILE:brume-reference> --rel 5e-3)
  foreach(p cpu tables null)
    add_test(NAME light_volumes/brume-reference/${p} COMMAND ${_lv_check} -- --path ${p})
    set_tests_properties(light_volumes/brume-reference/${p} PROPERTIES LABELS null)
  endforeach()
  foreach(p tables null)
    add_test(NAME light_volumes/brume-reference/${p}-vs-cpu COMMAND ${_lv_agree} --path ${p})
    set_tests_properties(light_volumes/brume-reference/${p}-vs-cpu PROPERTIES LABELS null)
  endforeach()
  if(TARGET brume_rhi_gl)
    add_test(NAME light_volumes/brume-reference/gl COMMAND ${_lv_check} -- --path gl)
    add_test(NAME light_volumes/brume-reference/gl-vs-cpu COMMAND ${_lv_agree} --path gl)
    set_tests_properties(light_volumes/brume-reference/gl light_volumes/brume-reference/gl-vs-cpu PROPERTIES LABELS gl)
  endif()
  # Bad input exits 2 naming the file, case and field, with nothing on stdout; a light on a lit interval exits 1.
  add_test(NAME light_volumes/brume-reference/bad-input COMMAND ${Python3_EXECUTABLE}
    ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_light_volume_errors.py --tool $<TARGET_FILE:brume-reference>)
  set_tests_properties(light_volumes/brume-reference/bad-input PROPERTIES LABELS null)
endif()
