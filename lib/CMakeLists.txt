include(GNUInstallDirs)
add_library(qorient INTERFACE)
add_library(qorient::qorient ALIAS qorient)
target_compile_features(qorient INTERFACE cxx_std_17)
target_include_directories(qorient INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

if(QORIENT_INSTALL)

  include(CMakePackageConfigHelpers)
  install(TARGETS qorient EXPORT qorientTargets)
  install(DIRECTORY include/qorient DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT qorientTargets NAMESPACE qorient:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/qorient)
  configure_package_config_file(cmake/qorientConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/qorientConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/qorient)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/qorientConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/qorientConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/qorientConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/qorient)
endif()
