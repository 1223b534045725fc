# Shadow maps of the render layer (included by engine/render/CMakeLists.txt): light matrices, the depth passes, the lookup's CPU twin.
target_sources(brume_render PRIVATE src/shadow_fit.cpp src/shadow_passes.cpp src/shadow_cpu_kernels.cpp src/shadow_sampling.cpp src/shadow_maps.cpp)
brume_add_shaders(brume_render NAMESPACE brume::render::shadow_shaders HEADER brume/render/shadow_shaders.hpp
  FILES shaders/shadow_common.glsl shaders/shadow_depth.vert)
