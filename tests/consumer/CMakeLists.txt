# Out-of-tree projects built against the install tree, as an embedding game engine would build:
# the first-contact consumer and sandbox/minimal_host (which also runs headless on GL).
add_test(NAME install/consumer
  COMMAND ${CMAKE_COMMAND} -DBRUME_BUILD_DIR=${PROJECT_BINARY_DIR}
          -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
          -DMINIMAL_HOST_SOURCE_DIR=${PROJECT_SOURCE_DIR}/sandbox/minimal_host
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install/consumer PROPERTIES LABELS "null;slow;install" TIMEOUT 300)
