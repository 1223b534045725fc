# brume_add_library(): one static library per engine area or module, with Brume's warnings and layout.
#
# Layout: <dir>/include/brume/<area>/*.hpp are public (installed under include/brume/),
# <dir>/src/*.cpp private. DEPS are public link dependencies, PRIVATE_DEPS private ones.
# A target sees only the headers of what it links: that is how "a module never includes
# rhi/gl" is enforced by the build rather than by review.

function(brume_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion -Wnon-virtual-dtor -Woverloaded-virtual)
  if(BRUME_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

function(brume_apply_sanitizers target)
  if(BRUME_SANITIZE)
    # GCC 12 reports false -Wmaybe-uninitialized in libstdc++ (std::regex, std::function) once the
    # sanitizers' instrumentation changes inlining; the release build keeps the warning.
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
      -fno-sanitize-recover=undefined -Wno-maybe-uninitialized)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# Test drivers get AddressSanitizer only; the engine and module code they call keeps both
# sanitizers. UBSan's instrumentation of every Catch2 assertion expression doubled the sanitizer
# build's compile time of the test sources (15 s -> 7 s for a typical suite file) while the UB it
# would find lives in the libraries. The link still pulls in the UBSan runtime the libraries need.
function(brume_apply_test_sanitizers target)
  if(BRUME_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address -fno-omit-frame-pointer -Wno-maybe-uninitialized)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

set_property(GLOBAL PROPERTY BRUME_EXPORTED_TARGETS "")

function(brume_add_library name)
  cmake_parse_arguments(ARG "" "EXPORT_NAME" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  if(ARG_SOURCES)
    add_library(${name} STATIC ${ARG_SOURCES})
    set(_scope PUBLIC)
  else()
    add_library(${name} INTERFACE)
    set(_scope INTERFACE)
  endif()
  if(NOT ARG_EXPORT_NAME)
    string(REGEX REPLACE "^brume_" "" ARG_EXPORT_NAME ${name})
  endif()
  add_library(Brume::${ARG_EXPORT_NAME} ALIAS ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${ARG_EXPORT_NAME})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_include_directories(${name} ${_scope}
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
  target_compile_features(${name} ${_scope} cxx_std_20)
  if(ARG_DEPS)
    target_link_libraries(${name} ${_scope} ${ARG_DEPS})
  endif()
  if(ARG_PRIVATE_DEPS)
    target_link_libraries(${name} PRIVATE ${ARG_PRIVATE_DEPS})
  endif()
  if(ARG_SOURCES)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    brume_set_warnings(${name})
    brume_apply_sanitizers(${name})
  endif()
  set_property(GLOBAL APPEND PROPERTY BRUME_EXPORTED_TARGETS ${name})
endfunction()

# brume_add_executable(): a program built with Brume's warnings (sandbox, tools, benchmarks).
function(brume_add_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  brume_set_warnings(${name})
  brume_apply_sanitizers(${name})
endfunction()
