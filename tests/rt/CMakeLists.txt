# Unit tests of the runtime's intersection routines (runtime/include/trax/rt) on
# the host: known hits and misses, zero direction components, grazing rays,
# watertightness on shared edges, BVH traversal against brute force on a loaded
# scene.
if(NOT TARGET trax_scene)
  return()
endif()
add_executable(trax_rt_tests IntersectTest.cpp TraversalTest.cpp
  HostMemoryForTests.cpp)
target_include_directories(trax_rt_tests PRIVATE
  ${CMAKE_SOURCE_DIR}/runtime/include)
# The headers' host flavour, with TRaX's rounding (no FMA contraction).
target_compile_definitions(trax_rt_tests PRIVATE TRAX_HOST=1
  TRAX_NO_GLOBAL_MATH=1
  TRAX_SAMPLE_CORNELL_DIR="${CMAKE_SOURCE_DIR}/samples/cornell")
target_compile_options(trax_rt_tests PRIVATE -ffp-contract=off)
target_link_libraries(trax_rt_tests PRIVATE trax_scene GTest::gtest_main)
gtest_discover_tests(trax_rt_tests DISCOVERY_TIMEOUT 30)
