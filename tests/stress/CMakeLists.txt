# Numerical stress tests of the runtime's ray-tracing routines on the host
# (docs/accuracy.md, "Numerical stress tests"): the robust trax::rt formulas
# against double-precision references, and the textbook ones
# (trax/rt/textbook.hpp) as controls whose known failures are counted. Compiled
# like tests/rt (trax_rt_test_support: TRAX_HOST, no FMA contraction, the
# rounding trax-sim does). TRAX_STRESS_SCALE (default 1.0) scales the ray
# counts.
if(TARGET trax_rt_test_support)
  add_executable(trax_stress_tests TextbookTest.cpp SphereStressTest.cpp
    WatertightStressTest.cpp AcneStressTest.cpp NonFiniteStressTest.cpp)
  target_link_libraries(trax_stress_tests PRIVATE trax_rt_test_support
    GTest::gtest_main)
  gtest_discover_tests(trax_stress_tests DISCOVERY_TIMEOUT 30
    PROPERTIES LABELS stress)
endif()

# The cornell sample's shading fed degenerate triangles, lights at shaded points and
# axis-aligned rays (nonfinite/), built by trax-cc for the host and for TRaX like the samples;
# no colour and no frame-buffer word may be NaN or infinite, and trax-sim must agree.
if(TARGET trax-cc AND TARGET Python3::Interpreter)
  include(${CMAKE_SOURCE_DIR}/cmake/TRaXInTree.cmake)
  trax_use_in_tree_compiler(${CMAKE_SOURCE_DIR}/samples/cornell/cornell.cpp)
  trax_add_executable(stress-cornell-nonfinite
    SOURCES nonfinite/CornellNonFinite.cpp HOST ${TRAX_IN_TREE_NO_TRAX})
  set(stress_sim_args)
  if(NOT TRAX_IN_TREE_NO_TRAX AND TARGET trax-sim)
    set(stress_sim_args
      --program $<TARGET_PROPERTY:stress-cornell-nonfinite,TRAX_OUTPUT>
      --sim $<TARGET_FILE:trax-sim>)
  endif()
  add_test(NAME stress-cornell-nonfinite
    COMMAND Python3::Interpreter
      ${CMAKE_CURRENT_SOURCE_DIR}/nonfinite/nonfinite_cornell.py
      --host-program $<TARGET_PROPERTY:stress-cornell-nonfinite-host,TRAX_OUTPUT>
      ${stress_sim_args}
      --sample-dir ${CMAKE_SOURCE_DIR}/samples/cornell
      --work-dir ${CMAKE_CURRENT_BINARY_DIR}/cornell-nonfinite-run)
  set_tests_properties(stress-cornell-nonfinite PROPERTIES LABELS stress)
endif()
