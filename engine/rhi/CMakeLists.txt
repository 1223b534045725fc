# RHI: the device interface (brume_rhi), the null backend (brume_rhi_null) and the GL 4.5 backend (brume_rhi_gl).
add_subdirectory(api)
add_subdirectory(null)
if(BRUME_WITH_GL)
  add_subdirectory(gl)
endif()
