# Engine areas, in dependency order: base <- math <- jobs <- ecs <- graph <- rhi <- assets/scene <- render.
add_subdirectory(base)
foreach(area math jobs ecs graph rhi assets scene render)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
