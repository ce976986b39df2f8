# Numerical stress tests of the runtime's ray-tracing routines on the host
# (docs/accuracy.md, "Numerical stress tests"): the robust trax::rt formulas
# against double-precision references, and the textbook ones
# (trax/rt/textbook.hpp) as controls whose known failures are counted. Compiled
# like tests/rt (TRAX_HOST, no FMA contraction: the rounding trax-sim does).
# TRAX_STRESS_SCALE (default 1.0) scales the ray counts.
if(NOT TARGET trax_scene)
  return()
endif()
add_executable(trax_stress_tests TextbookTest.cpp SphereStressTest.cpp
  WatertightStressTest.cpp AcneStressTest.cpp NonFiniteStressTest.cpp
  ${CMAKE_SOURCE_DIR}/tests/rt/HostMemoryForTests.cpp)
target_include_directories(trax_stress_tests PRIVATE
  ${CMAKE_SOURCE_DIR}/runtime/include)
target_compile_definitions(trax_stress_tests PRIVATE TRAX_HOST=1
  TRAX_NO_GLOBAL_MATH=1)
target_compile_options(trax_stress_tests PRIVATE -ffp-contract=off)
target_link_libraries(trax_stress_tests PRIVATE trax_scene GTest::gtest_main)
gtest_discover_tests(trax_stress_tests DISCOVERY_TIMEOUT 30
  PROPERTIES LABELS stress)
