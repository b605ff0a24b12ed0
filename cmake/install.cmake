# `cmake --install`: headers, the libraries, the CLI and a psdConfig.cmake, so
# that a C++ project can find_package(psd) and link psd::core (and the rest).
include(CMakePackageConfigHelpers)

install(TARGETS ${PSD_LIBRARIES}
  EXPORT psdTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS psd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/psd DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT psdTargets NAMESPACE psd:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/psd)

if(TARGET psd_reacher)
  set(PSD_WITH_MUJOCO ON)
else()
  set(PSD_WITH_MUJOCO OFF)
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/psdConfig.cmake.in ${PROJECT_BINARY_DIR}/psdConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/psd)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/psdConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/psdConfig.cmake ${PROJECT_BINARY_DIR}/psdConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/psd)
