# brume_rhi_null: the host-memory device (validation, canonical trace, CPU kernels on the job system).
brume_add_library(brume_rhi_null
  SOURCES src/null_device.cpp src/null_raster.cpp src/fnv.cpp
  DEPS brume_rhi brume_jobs)
