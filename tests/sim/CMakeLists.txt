add_executable(trax-sim-tests FormatTest.cpp)
target_link_libraries(trax-sim-tests PRIVATE trax_format GTest::gtest_main)
gtest_discover_tests(trax-sim-tests DISCOVERY_TIMEOUT 60)
