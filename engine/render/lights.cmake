# Many lights in the render layer (included by engine/render/CMakeLists.txt): cull radii and records, the tile cull pass and its CPU twin.
target_sources(brume_render PRIVATE src/light_cull.cpp src/light_cull_kernel.cpp src/light_cull_pass.cpp)
brume_add_shaders(brume_render NAMESPACE brume::render::light_shaders HEADER brume/render/light_shaders.hpp
  FILES shaders/light_cull.comp)
