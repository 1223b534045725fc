# The subsurface ground truth: the random walk's tallies (tools/subsurface_mc) against exact
# transport, and the small instance of brume-subsurface-compare's slab case.
if(TARGET brume_subsurface_mc)
  brume_add_test_suite(brume_subsurface_tallies_tests
    SOURCES random_walk_tallies_test.cpp
    DEPS brume_subsurface_mc)
endif()
if(TARGET brume_subsurface_compare)
  brume_add_test_suite(brume_subsurface_compare_tests
    SOURCES slab_case_test.cpp
    DEPS brume_subsurface_compare)
endif()
