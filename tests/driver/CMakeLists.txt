# The installed CMake package used by a student's project (find_package(TRaX)).
if(TARGET trax-cc)
  add_test(NAME cmake-package
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake_package_test.sh ${CMAKE_BINARY_DIR}
      ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cmake-package-run)
  # trax_add_executable() rebuilds exactly when a header changes (depfiles), with both
  # generators students use.
  add_test(NAME cmake-depfile-ninja
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake_depfile_test.sh ${CMAKE_BINARY_DIR}
      ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cmake-depfile-ninja Ninja)
  add_test(NAME cmake-depfile-make
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake_depfile_test.sh ${CMAKE_BINARY_DIR}
      ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cmake-depfile-make "Unix Makefiles")
endif()
