brume_add_library(brume_base
  SOURCES src/log.cpp src/error.cpp src/assert.cpp
  DEPS Threads::Threads fmt::fmt)
