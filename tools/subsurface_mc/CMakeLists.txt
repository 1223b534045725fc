# brume_subsurface_mc: a Monte Carlo random walk of subsurface transport (slab and sphere), the
# ground truth the subsurface techniques (translucent_brdf, sslpv) compare against. Tools and tests only.
brume_add_library(brume_subsurface_mc
  SOURCES src/random_walk.cpp src/albedo_problem.cpp
  DEPS brume_base brume_math)
