# trax_profile: the collector and the report on hand-made programs (the source-level checks
# with trax-cc -g are lit tests in tests/lit/Profile).
add_executable(trax-profile-tests CollectorTest.cpp)
target_link_libraries(trax-profile-tests PRIVATE trax_profile GTest::gtest_main)
gtest_discover_tests(trax-profile-tests DISCOVERY_TIMEOUT 60)
