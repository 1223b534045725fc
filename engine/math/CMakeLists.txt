# brume_math: thin numeric layer over GLM: constants, Legendre polynomials, HG phase, quadrature, seeded rng.
brume_add_library(brume_math
  SOURCES src/legendre.cpp src/hg_phase.cpp src/gauss_legendre.cpp src/rng.cpp
  DEPS brume_base glm::glm)
