# brume_assets: glTF 2.0 load/save (tinygltf + Draco) to and from scene::SceneData.
brume_add_library(brume_assets
  SOURCES
    src/light_units.cpp
    src/glb_container.cpp
    src/accessor_reader.cpp
    src/gltf_loader.cpp
    src/gltf_load_meshes.cpp
    src/gltf_load_draco.cpp
    src/gltf_load_materials.cpp
    src/gltf_load_translucent.cpp
    src/gltf_load_lights.cpp
    src/gltf_load_media.cpp
    src/gltf_load_nodes.cpp
    src/gltf_writer.cpp
  DEPS brume_base brume_scene
  PRIVATE_DEPS brume_tinygltf nlohmann_json::nlohmann_json)

# libFuzzer target for the loader (clang only): cmake -DBRUME_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++
# -DCMAKE_C_COMPILER=clang, then: brume_fuzz_gltf -max_total_time=60 <corpus dir> tests/data/gltf
option(BRUME_FUZZ "Build the libFuzzer target for the glTF loader (clang)" OFF)
if(BRUME_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BRUME_FUZZ needs clang (libFuzzer); configure with CMAKE_CXX_COMPILER=clang++")
  endif()
  target_compile_options(brume_assets PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  add_executable(brume_fuzz_gltf fuzz/gltf_fuzz.cpp)
  target_link_libraries(brume_fuzz_gltf PRIVATE brume_assets)
  target_compile_options(brume_fuzz_gltf PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(brume_fuzz_gltf PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
