# brume_jobs: the work-stealing job system (parallel_for, job graphs, pinned GL thread, serial mode).
brume_add_library(brume_jobs
  SOURCES src/job_system.cpp src/parallel_for.cpp
  DEPS brume_base)
