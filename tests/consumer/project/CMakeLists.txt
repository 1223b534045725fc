# A minimal host program that embeds Brume from its install tree: one fogged frame on the null device.
cmake_minimum_required(VERSION 3.25)
project(brume_consumer LANGUAGES C CXX)
find_package(Brume CONFIG REQUIRED)
add_executable(brume_consumer main.cpp)
target_compile_features(brume_consumer PRIVATE cxx_std_20)
target_link_libraries(brume_consumer PRIVATE Brume::airlight_passes Brume::rhi_null)
