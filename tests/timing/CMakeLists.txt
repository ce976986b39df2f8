add_executable(trax-timing-tests MicrobenchmarkTest.cpp DeterminismTest.cpp ConfigTest.cpp
  MemorySystemTest.cpp)
target_link_libraries(trax-timing-tests PRIVATE trax_timing GTest::gtest_main)
gtest_discover_tests(trax-timing-tests DISCOVERY_TIMEOUT 60)
