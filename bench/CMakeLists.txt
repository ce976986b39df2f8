# Benchmarks (Google Benchmark), one directory per component; run by hand, not by ctest
# (accuracy: the run-time-against-error sweep, `ninja bench-accuracy`; its smoke test is in ctest).
foreach(dir scene sim timing compile accuracy codegen)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
