# brume_scene: components as plain data, SceneData, procedural builders, camera paths.
brume_add_library(brume_scene
  SOURCES
    src/validate_components.cpp
    src/scene_data.cpp
    src/scene_summary.cpp
    src/mesh_ops.cpp
    src/geometry.cpp
    src/pavilion.cpp
    src/marching_tetrahedra.cpp
    src/slime.cpp
    src/cloudscape.cpp
    src/atrium.cpp
    src/cathedral.cpp
    src/translucent_scene.cpp
    src/camera_path.cpp
    src/camera_path_sampler.cpp
    src/camera_path_player.cpp
    src/camera_path_json.cpp
  DEPS brume_base glm::glm
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

# The ECS bridge (instantiate, drive_camera) is its own target, so brume_scene never waits on
# the ECS and builds where a host engine brings its own.
if(TARGET brume_ecs)
  brume_add_library(brume_scene_ecs
    SOURCES src/instantiate.cpp
    DEPS brume_scene brume_ecs)
endif()
