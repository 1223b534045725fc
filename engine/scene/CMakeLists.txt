# brume_scene: components as plain data, SceneData, procedural builders, camera paths.
brume_add_library(brume_scene
  SOURCES
    src/validate_components.cpp
    src/scene_data.cpp
    src/scene_summary.cpp
    src/mesh_ops.cpp
    src/camera_path.cpp
    src/camera_path_sampler.cpp
    src/camera_path_player.cpp
    src/camera_path_json.cpp
    # The procedural scenes and what only they use (parametric meshes, the seeded generator,
    # marching tetrahedra), apart from the component types above.
    src/translucent_presets.cpp
    src/builders/procedural_scenes.cpp
    src/builders/geometry.cpp
    src/builders/marching_tetrahedra.cpp
    src/builders/pavilion.cpp
    src/builders/atrium.cpp
    src/builders/cathedral.cpp
    src/builders/translucent_scene.cpp
    src/builders/slime.cpp
    src/builders/cloudscape.cpp
    src/builders/village.cpp
    src/builders/fan.cpp
    src/builders/scene_animation.cpp
    src/builders/cage.cpp
  DEPS brume_base brume_math glm::glm
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

# The ECS bridge (instantiate, drive_camera) is its own target, so brume_scene never waits on
# the ECS and builds where a host engine brings its own.
if(TARGET brume_ecs)
  brume_add_library(brume_scene_ecs
    SOURCES src/instantiate.cpp
    DEPS brume_scene brume_ecs)
endif()
