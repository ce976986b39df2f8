# The cycle-level model (docs/timing.md): runs programs through trax_sim's step() and decides
# in which cycle each instruction issues.
add_library(trax_timing STATIC
  TimingConfig.cpp Cache.cpp Dram.cpp TimingStats.cpp EpochPool.cpp TimingMachine.cpp)
target_include_directories(trax_timing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(nlohmann_json REQUIRED)
target_link_libraries(trax_timing PUBLIC trax_sim nlohmann_json::nlohmann_json Threads::Threads)

# trax-sim's --timing options and run (linked into trax-sim; CLI11 is header-only).
add_library(trax_timing_cli STATIC cli/TimingCli.cpp Progress.cpp)
target_link_libraries(trax_timing_cli PUBLIC trax_timing PRIVATE trax_debuginfo)
