# The TRaX CMake package: find_package(TRaX) + trax_add_executable() for students' projects.
configure_file(TRaXConfig.cmake.in ${CMAKE_BINARY_DIR}/cmake/TRaXConfig.cmake @ONLY)
include(CMakePackageConfigHelpers)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/TRaXConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/TRaXConfig.cmake
  ${CMAKE_BINARY_DIR}/cmake/TRaXConfigVersion.cmake TRaXFunctions.cmake
  DESTINATION lib/cmake/TRaX)
