# Installs Brume into a scratch prefix, then configures, builds and runs two projects that use
# find_package(Brume): the first-contact consumer, and sandbox/minimal_host (Brume::brume), which
# checks its host-fed frame against a registry-fed one and that its fog is in the frame, and on GL
# its own forward renderer's frame with Brume's fog and god rays composited into its textures.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BRUME_BUILD_DIR} --prefix ${WORK_DIR}/prefix
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()

# Configures and builds one project against the install tree, into ${WORK_DIR}/<name>.
function(build_against_install name source)
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${source} -B ${WORK_DIR}/${name} -G Ninja
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: configure against the installed package failed (${rc})")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/${name} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: build against the installed package failed (${rc})")
  endif()
endfunction()

build_against_install(build ${CONSUMER_SOURCE_DIR})
execute_process(COMMAND ${WORK_DIR}/build/brume_consumer RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "consumer said: ${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "consumer exited with ${rc}")
endif()

build_against_install(minimal_host ${MINIMAL_HOST_SOURCE_DIR})
execute_process(COMMAND ${WORK_DIR}/minimal_host/brume-minimal-host --device null --god-rays
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "minimal host (null) said: ${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "minimal host on null exited with ${rc}")
endif()
# On GL the host makes its own headless EGL context; without one it exits 77: skipped here, a
# failure under CI=true, as for the GL suites (CI has llvmpipe).
# --host-targets: the host also draws the pavilion with its own forward renderer into its own GL
# textures and Brume composites the fog, god rays and a cloud bank (--clouds) into them.
execute_process(COMMAND ${WORK_DIR}/minimal_host/brume-minimal-host --device gl --size 160 90 --god-rays --clouds --host-targets
  --out ${WORK_DIR}/minimal_host/frame_gl.ppm --out-host ${WORK_DIR}/minimal_host/frame_gl_host_targets.ppm
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "minimal host (gl) said: ${out}${err}")
if(rc EQUAL 77 AND NOT "$ENV{CI}" STREQUAL "true")
  message(STATUS "minimal host on GL skipped: no GL context")
elseif(NOT rc EQUAL 0)
  message(FATAL_ERROR "minimal host on GL exited with ${rc}")
endif()
