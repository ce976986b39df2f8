add_executable(trax-sim-tests FormatTest.cpp SemanticsTest.cpp SpecialFunctionsTest.cpp SyncTest.cpp FaultTest.cpp LoaderTest.cpp IsaTest.cpp
  DeterminismTest.cpp RandomProgramTest.cpp FloatExactnessTest.cpp)
target_link_libraries(trax-sim-tests PRIVATE trax_sim GTest::gtest_main)
gtest_discover_tests(trax-sim-tests DISCOVERY_TIMEOUT 60)

add_test(NAME trax-sim-cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli-test.sh $<TARGET_FILE:trax-sim> $<TARGET_FILE:trax-mkdemo>)
