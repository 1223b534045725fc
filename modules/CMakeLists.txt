# Technique modules: each depends on engine/render, graph, rhi (interface), math and base, never on another module.
foreach(m airlight light_volumes sslpv clouds translucent_brdf)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()
