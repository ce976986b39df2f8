# Benchmarks (Google Benchmark), one directory per component; run by hand, not by ctest.
foreach(dir scene sim timing compile)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
