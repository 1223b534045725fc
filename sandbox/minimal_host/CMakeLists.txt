# brume-minimal-host: a host engine built against the INSTALLED Brume package, as a game engine
# would build it (tests/consumer installs Brume, then configures, builds and runs this project).
cmake_minimum_required(VERSION 3.25)
project(brume_minimal_host LANGUAGES C CXX)
find_package(Brume CONFIG REQUIRED)
add_executable(brume-minimal-host main.cpp host_world.cpp)
target_compile_features(brume-minimal-host PRIVATE cxx_std_20)
target_compile_options(brume-minimal-host PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(DEFINED ENV{CI} AND "$ENV{CI}" STREQUAL "true")
  target_compile_options(brume-minimal-host PRIVATE -Werror)
endif()
target_link_libraries(brume-minimal-host PRIVATE Brume::brume)
# With GL the host also draws its own geometry (host_forward_renderer.cpp), calling the driver
# through libOpenGL itself, and hands Brume its colour and depth textures (--host-targets).
if(BRUME_WITH_GL)
  find_package(OpenGL REQUIRED COMPONENTS OpenGL)
  target_sources(brume-minimal-host PRIVATE host_forward_renderer.cpp host_target_frames.cpp)
  target_link_libraries(brume-minimal-host PRIVATE OpenGL::OpenGL)
endif()
