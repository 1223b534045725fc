# brume_rhi: the device interface, the command set, the validation layer and the error catalogue. No GL here.
brume_add_library(brume_rhi
  SOURCES src/errors.cpp src/local_size.cpp src/format.cpp src/command_list.cpp src/device.cpp src/validation.cpp src/write_tracker.cpp src/timer_pool.cpp
          src/cpu_raster.cpp src/cpu_sampling.cpp
  DEPS brume_base)
