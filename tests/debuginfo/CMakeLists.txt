# trax_debuginfo: DWARF source locations and the fault-report text built from them.
add_executable(trax-debuginfo-tests SourceMapTest.cpp FaultLocationTest.cpp SourceLookupsTest.cpp)
target_link_libraries(trax-debuginfo-tests PRIVATE trax_debuginfo GTest::gtest_main)
target_compile_definitions(trax-debuginfo-tests PRIVATE
  TRAX_FUZZ_CORPUS="${CMAKE_SOURCE_DIR}/fuzz/corpus"
  TRAX_FUZZ_REGRESSIONS="${CMAKE_SOURCE_DIR}/fuzz/regressions")
gtest_discover_tests(trax-debuginfo-tests DISCOVERY_TIMEOUT 60)
