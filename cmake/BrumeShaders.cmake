# brume_add_shaders(): embeds a target's GLSL into its binary and validates every file with glslangValidator.
#
#   brume_add_shaders(<target> NAMESPACE <c++ namespace> HEADER <include path of the generated header>
#                     FILES <.vert/.geom/.frag/.comp/.glsl files> [INCLUDE_DIRS <dirs>])
#
# `#include "x.glsl"` is resolved at build time (relative to the including file, then INCLUDE_DIRS),
# with `#line` directives whose source-string numbers index the generated `<name>_files` table, so a
# compile error can be reported against the file and line the author wrote. An installed Brume
# carries its shaders in its libraries and needs no source tree.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(BRUME_EMBED_SHADERS_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/../tools/embed_shaders.py CACHE INTERNAL "")
set(BRUME_SHARED_SHADER_DIRS ${CMAKE_CURRENT_LIST_DIR}/../engine/render/shaders
  ${CMAKE_CURRENT_LIST_DIR}/../engine/render/include/brume/render CACHE INTERNAL "")

function(brume_add_shaders target)
  cmake_parse_arguments(ARG "" "NAMESPACE;HEADER" "FILES;INCLUDE_DIRS" ${ARGN})
  set(_gen_include ${CMAKE_CURRENT_BINARY_DIR}/generated/include)
  set(_header ${_gen_include}/${ARG_HEADER})
  set(_resolved_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/glsl)
  set(_inputs)
  foreach(f ${ARG_FILES})
    get_filename_component(_abs ${f} ABSOLUTE)
    list(APPEND _inputs ${_abs})
  endforeach()
  set(_incs ${ARG_INCLUDE_DIRS} ${BRUME_SHARED_SHADER_DIRS})
  # Dependencies on included files are not known before the first run; depending on every shader-ish
  # file of the include dirs keeps rebuilds right at the cost of over-rebuilding a tiny generated file.
  set(_deps ${_inputs})
  foreach(d ${_incs})
    file(GLOB _d CONFIGURE_DEPENDS ${d}/*.glsl ${d}/*.h)
    list(APPEND _deps ${_d})
  endforeach()
  set(_resolved)
  foreach(f ${_inputs})
    get_filename_component(_n ${f} NAME)
    if(_n MATCHES "\\.glsl$")
      list(APPEND _resolved ${_resolved_dir}/${_n}.check.comp)
    else()
      list(APPEND _resolved ${_resolved_dir}/${_n})
    endif()
  endforeach()
  add_custom_command(OUTPUT ${_header} ${_resolved}
    COMMAND ${Python3_EXECUTABLE} ${BRUME_EMBED_SHADERS_SCRIPT}
      --namespace ${ARG_NAMESPACE} --header ${_header} --resolved-dir ${_resolved_dir}
      --include-dirs ${_incs} --files ${_inputs}
    DEPENDS ${_deps} ${BRUME_EMBED_SHADERS_SCRIPT}
    COMMENT "Embedding shaders of ${target}"
    VERBATIM)
  target_sources(${target} PRIVATE ${_header})
  target_include_directories(${target} PRIVATE $<BUILD_INTERFACE:${_gen_include}>)
  if(BRUME_BUILD_TESTS AND GLSLANG_VALIDATOR)
    foreach(r ${_resolved})
      get_filename_component(_n ${r} NAME)
      string(REGEX REPLACE "\\.check\\.comp$" "" _n ${_n})
      add_test(NAME glsl/${target}/${_n} COMMAND ${GLSLANG_VALIDATOR} ${r})
      set_tests_properties(glsl/${target}/${_n} PROPERTIES LABELS "null;glsl")
    endforeach()
  endif()
endfunction()
