# brume_bench: one Google Benchmark executable; each area adds <area>_bench.cpp here (names like `ecs/view2/1M`).
file(GLOB _bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(brume_bench ${_bench_sources})
brume_set_warnings(brume_bench)
target_link_libraries(brume_bench PRIVATE benchmark::benchmark benchmark::benchmark_main)
# Every engine library that exists is linked; a bench file only uses what it includes.
foreach(t brume_base brume_math brume_jobs brume_ecs brume_graph brume_rhi brume_rhi_null brume_rhi_gl brume_airlight_passes
          brume_assets brume_scene brume_render brume_airlight brume_clouds brume_clouds_passes brume_glad brume_light_volumes brume_light_volumes_passes brume_sslpv brume_sslpv_passes brume_translucent_brdf_passes)
  if(TARGET ${t})
    target_link_libraries(brume_bench PRIVATE ${t})
  endif()
endforeach()
if(TARGET brume_gl_test_support)
  target_include_directories(brume_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/gl/support/include)
endif()
target_compile_definitions(brume_bench PRIVATE BRUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
