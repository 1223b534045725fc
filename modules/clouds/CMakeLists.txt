# brume_clouds: technique 4 (Max et al. 2004): the diffusion equation on
# voxel grids (assembly, red-black Gauss-Seidel, multigrid) and the `diffusion` reference tool; the
# lighting pipeline after it: reduced incident radiance (96 bins), the bake, the final gather.
brume_add_library(brume_clouds
  SOURCES src/diffusion_system.cpp src/red_black_gauss_seidel.cpp src/multigrid.cpp src/diffusion_solver.cpp
    src/box_problem.cpp src/cloud_diffusion.cpp
    src/cloud_medium.cpp src/direction_bins.cpp src/cloud_lighting.cpp src/incident_radiance.cpp src/cloud_bake.cpp
    src/cloud_camera.cpp src/cloud_gather.cpp src/cloud_path_tracer.cpp src/cloud_low_density.cpp src/cloud_viewing_cube.cpp src/cloud_clear_air.cpp src/cloud_cube_field.cpp
  DEPS brume_jobs brume_scene brume_math brume_base glm::glm)

# brume_clouds_passes: technique 4 in the frame: CloudsModule (the three-channel frame bake on the job
# system, the 3-D textures), the clouds-gather pass and its CPU twin.
if(TARGET brume_render)
  brume_add_library(brume_clouds_passes
    SOURCES src/clouds_frame_bake.cpp src/clouds_module.cpp src/clouds_gather_kernel.cpp
    DEPS brume_clouds brume_render brume_scene brume_jobs)
  brume_add_shaders(brume_clouds_passes NAMESPACE brume::clouds::shaders HEADER brume/clouds/clouds_passes_shaders.hpp
    FILES shaders/clouds_pass_inputs.glsl shaders/clouds_gather.frag
    INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
  # brume-clouds-frame-figures: the cloudscape through the whole frame into docs/clouds/.
  if(TARGET brume_rhi_gl)
    brume_add_executable(brume-clouds-frame-figures SOURCES src/clouds_module_figures.cpp
      DEPS brume_clouds_passes brume_render brume_rhi_gl brume_rhi_null brume_scene brume_scene_ecs brume_jobs brume_figure_kit)
  endif()
endif()

# brume_clouds_reference: `brume-reference diffusion PROBLEM.json` as a function for the dispatcher.
brume_add_library(brume_clouds_reference
  SOURCES src/problem_json.cpp src/diffusion_reference.cpp
  DEPS brume_clouds nlohmann_json::nlohmann_json)
brume_add_executable(brume-clouds-reference SOURCES tools/brume_clouds_reference_main.cpp
  DEPS brume_clouds_reference)

# brume-clouds-mc: the Monte Carlo ground truth and the pipeline's per-stage comparison against it.
brume_add_executable(brume-clouds-mc SOURCES tools/brume_clouds_mc_main.cpp
  DEPS brume_clouds brume_jobs brume_figure_kit nlohmann_json::nlohmann_json)

# brume-clouds-figures: the pipeline's pictures of the cloudscape into docs/clouds/.
brume_add_executable(brume-clouds-figures SOURCES tools/brume_clouds_figures_main.cpp
  DEPS brume_clouds brume_scene brume_jobs brume_figure_kit)

if(BRUME_BUILD_TESTS)
  # The tool on committed problems: the Dirichlet slab's exact 3-point solution, second-order
  # convergence to the continuum slab and point source, and bad input.
  add_test(NAME clouds/brume-clouds-reference/diffusion
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_diffusion_tool.py
      --tool $<TARGET_FILE:brume-clouds-reference>
      --problems ${CMAKE_CURRENT_SOURCE_DIR}/tools/problems
      --ref ${PROJECT_SOURCE_DIR}/tests/data/reference/diffusion.json)
  set_tests_properties(clouds/brume-clouds-reference/diffusion PROPERTIES LABELS null)
  # The ground-truth tool on its tiny scene (a few seconds): determinism over threads, sane images,
  # every comparison stage, bad input.
  add_test(NAME clouds/brume-clouds-mc/tiny
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_mc_tool.py --tool $<TARGET_FILE:brume-clouds-mc>)
  set_tests_properties(clouds/brume-clouds-mc/tiny PROPERTIES LABELS null)
endif()
