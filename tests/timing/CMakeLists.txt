# The builder-made ray caster lives in bench/timing (built even when the benchmarks are not).
if(NOT TARGET trax_raycast_program)
  include(${CMAKE_SOURCE_DIR}/bench/timing/RayCastProgram.cmake)
endif()
add_executable(trax-timing-tests MicrobenchmarkTest.cpp DeterminismTest.cpp ConfigTest.cpp
  MemorySystemTest.cpp RayCastTest.cpp FaultTest.cpp PcProfileTest.cpp AreaEnergyTest.cpp
  StatsJsonTest.cpp ProgressTest.cpp)
target_link_libraries(trax-timing-tests PRIVATE trax_timing trax_timing_cli trax_raycast_program trax_scene
  GTest::gtest_main)
target_compile_definitions(trax-timing-tests PRIVATE TRAX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(trax-timing-tests DISCOVERY_TIMEOUT 60)

add_test(NAME trax-timing-cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli-test.sh $<TARGET_FILE:trax-sim> $<TARGET_FILE:trax-mkdemo>)
