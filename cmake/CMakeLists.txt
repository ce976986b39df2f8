# The TRaX CMake package: find_package(TRaX) + trax_add_executable() for students' projects.
configure_file(TRaXConfig.cmake.in ${CMAKE_BINARY_DIR}/cmake/TRaXConfig.cmake @ONLY)
include(CMakePackageConfigHelpers)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/TRaXConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/TRaXConfig.cmake
  ${CMAKE_BINARY_DIR}/cmake/TRaXConfigVersion.cmake TRaXFunctions.cmake
  DESTINATION lib/cmake/TRaX)

# The whole toolchain for `cmake --install`: trax-cc and the runtime install themselves; the
# other components' tools and the backend library are installed from here (their
# directories define no install rules), so that an installed trax-cc finds
# <prefix>/lib/libTRaX.so and <prefix>/bin/trax-ld next to it.
foreach(tool trax-sim trax-ld trax-as trax-objdump trax-llc)
  if(TARGET ${tool})
    install(TARGETS ${tool} RUNTIME DESTINATION bin)
  endif()
endforeach()
if(TARGET TRaX)
  install(TARGETS TRaX LIBRARY DESTINATION lib)
endif()
