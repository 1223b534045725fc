# brume_doc_snippets: every ```cpp block of the READMEs (README.md, engine/*/README.md,
# modules/*/README.md) compiled as its own translation unit, as part of the normal build, so a
# README that shows a function that does not exist fails the build (tests/docs/README.md).
file(GLOB _readmes CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/engine/*/README.md ${PROJECT_SOURCE_DIR}/modules/*/README.md)
# Re-extract when a README or the extractor changes (cmake re-runs itself on these).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_readmes} ${CMAKE_CURRENT_SOURCE_DIR}/extract_snippets.py)
execute_process(
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/extract_snippets.py
    --root ${PROJECT_SOURCE_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/snippets ${_readmes}
  OUTPUT_VARIABLE _snippets
  ERROR_VARIABLE _error
  RESULT_VARIABLE _result)
if(NOT _result EQUAL 0)
  message(FATAL_ERROR "README snippets: ${_error}")
endif()
string(STRIP "${_snippets}" _snippets)
string(REPLACE "\n" ";" _snippets "${_snippets}")

if(_snippets)
  add_library(brume_doc_snippets OBJECT ${_snippets})
  # A snippet may use any public library; it sees exactly the headers a host linking them sees.
  foreach(lib brume_base brume_math brume_jobs brume_ecs brume_graph brume_rhi brume_rhi_null brume_scene
              brume_scene_ecs brume_assets brume_render brume_airlight brume_umbrella)
    if(TARGET ${lib})
      target_link_libraries(brume_doc_snippets PRIVATE ${lib})
    endif()
  endforeach()
  brume_set_warnings(brume_doc_snippets)
  # Illustrations end with a value the reader goes on to use; everything else warns as in the engine.
  target_compile_options(brume_doc_snippets PRIVATE -Wno-unused-variable -Wno-unused-but-set-variable
    -Wno-unused-function)
endif()

# The extractor itself: which blocks it takes, where #line points, that a removed block goes.
add_test(NAME docs/extract_snippets
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/extract_snippets_test.py
    ${CMAKE_CURRENT_SOURCE_DIR}/extract_snippets.py ${CMAKE_CURRENT_BINARY_DIR}/extract_test)
set_tests_properties(docs/extract_snippets PROPERTIES LABELS null)
