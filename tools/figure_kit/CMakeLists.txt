# brume_figure_kit: the canvas (bitmap font, rectangles) and PNG writing that figure generators and the sandbox share.
brume_add_library(brume_figure_kit
  SOURCES src/canvas.cpp
  DEPS brume_base PkgConfig::STB)

# `figures`: runs every module's figure generator into docs/<module>/. A module with a generator
# adds a target that runs it and makes `figures` depend on it (modules/airlight/tools/figures.cmake).
add_custom_target(figures COMMENT "Figures of every module into docs/<module>/")
