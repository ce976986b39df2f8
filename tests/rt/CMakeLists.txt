# Unit tests of the runtime's intersection routines (runtime/include/trax/rt) on
# the host: known hits and misses, zero direction components, grazing rays,
# watertightness on shared edges, BVH traversal against brute force on a loaded
# scene.
if(NOT TARGET trax_rt_test_support)
  return()
endif()
add_executable(trax_rt_tests IntersectTest.cpp TraversalTest.cpp)
target_compile_definitions(trax_rt_tests PRIVATE
  TRAX_SAMPLE_CORNELL_DIR="${CMAKE_SOURCE_DIR}/samples/cornell")
target_link_libraries(trax_rt_tests PRIVATE trax_rt_test_support
  GTest::gtest_main)
gtest_discover_tests(trax_rt_tests DISCOVERY_TIMEOUT 30)
