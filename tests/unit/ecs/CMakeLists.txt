# Unit tests of engine/ecs: handles, storage and views under mutation, owning groups, hooks, scheduler.
brume_add_test_suite(brume_ecs_tests
  SOURCES registry_test.cpp view_test.cpp group_test.cpp scheduler_test.cpp
  DEPS brume_ecs brume_jobs)
