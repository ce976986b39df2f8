# trax-sim speed benchmark (docs/performance.md "Functional simulator"); run by hand:
#   ninja bench-sim
add_executable(trax-bench-sim BenchSim.cpp)
target_link_libraries(trax-bench-sim PRIVATE trax_sim)
add_custom_target(bench-sim COMMAND trax-bench-sim DEPENDS trax-bench-sim USES_TERMINAL)
