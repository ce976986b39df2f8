# The installed CMake package used by a student's project (find_package(TRaX)).
if(TARGET trax-cc)
  add_test(NAME cmake-package
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake_package_test.sh ${CMAKE_BINARY_DIR}
      ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cmake-package-run)
endif()
