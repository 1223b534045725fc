# brume_sslpv: technique 3 (subsurface light propagation volumes, Borlum et al. 2011), its CPU heart:
# 2-band SH, the transfer matrices by numerical integration, the float propagation kernel, injection math.
brume_add_library(brume_sslpv
  SOURCES src/sh2.cpp src/propagation_matrices.cpp src/lpv_grid.cpp src/lpv_medium.cpp src/lpv_propagator.cpp src/rsm_solid_angle.cpp src/interface_optics.cpp src/lpv_injection.cpp
  DEPS brume_math brume_base brume_jobs)
