# Unit tests of engine/jobs: coverage, determinism across thread counts, dependencies, errors, pinning.
brume_add_test_suite(brume_jobs_tests
  SOURCES job_system_test.cpp host_scheduler_test.cpp parallel_for_test.cpp
  DEPS brume_jobs)
