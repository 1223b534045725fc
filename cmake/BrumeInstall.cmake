# Installs the libraries, headers and a CMake package: find_package(Brume CONFIG) gives Brume::<area>.
include(CMakePackageConfigHelpers)
get_property(_brume_targets GLOBAL PROPERTY BRUME_EXPORTED_TARGETS)
install(TARGETS ${_brume_targets} EXPORT BrumeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(_brume_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/Brume)
install(EXPORT BrumeTargets NAMESPACE Brume:: DESTINATION ${_brume_cmake_dir})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/BrumeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/BrumeConfig.cmake INSTALL_DESTINATION ${_brume_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/BrumeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/BrumeConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/BrumeConfigVersion.cmake
  DESTINATION ${_brume_cmake_dir})
