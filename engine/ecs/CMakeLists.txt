# brume_ecs: entities (index + generation), sparse-set component storage, views, owning groups, scheduler.
brume_add_library(brume_ecs
  SOURCES src/component_id.cpp src/scheduler.cpp
  DEPS brume_base brume_jobs)
