# Brume: light in participating media, as an embeddable C++20 rendering subsystem.
cmake_minimum_required(VERSION 3.25)
project(Brume VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# CI builds with warnings as errors; a user's first build should not fail on a new compiler's warning.
if(DEFINED ENV{CI} AND "$ENV{CI}" STREQUAL "true")
  set(_brume_werror_default ON)
else()
  set(_brume_werror_default OFF)
endif()
option(BRUME_WERROR "Treat warnings as errors" ${_brume_werror_default})
option(BRUME_BUILD_TESTS "Build the tests" ON)
option(BRUME_BUILD_BENCH "Build brume_bench (Google Benchmark)" ON)
option(BRUME_BUILD_SANDBOX "Build brume-sandbox" ON)
option(BRUME_WITH_GL "Build the OpenGL 4.5 backend" ON)
option(BRUME_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(BrumeDependencies)
include(BrumeTargets)
include(BrumeShaders)

if(BRUME_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(third_party)
add_subdirectory(engine)
add_subdirectory(modules)
if(BRUME_BUILD_SANDBOX AND BRUME_WITH_GL AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sandbox/CMakeLists.txt)
  add_subdirectory(sandbox)
endif()
if(BRUME_BUILD_TESTS)
  add_subdirectory(tests)
endif()

include(BrumeInstall)
