# The builder-made ray caster, shared by the timing tests and the timing benchmark. Included by
# whichever of tests/timing and bench/timing comes first; the benchmarks may be left out
# (TRAX_BENCHMARKS=OFF, the sanitizer build) while the tests still need it.
add_library(trax_raycast_program STATIC ${CMAKE_CURRENT_LIST_DIR}/RayCastProgram.cpp)
target_include_directories(trax_raycast_program PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(trax_raycast_program PUBLIC trax_sim)
