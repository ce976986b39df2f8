# Cycle-level model speed benchmark (docs/timing.md "Speed"); run by hand:
#   ninja bench-timing
if(NOT TARGET trax_raycast_program)
  include(${CMAKE_CURRENT_SOURCE_DIR}/RayCastProgram.cmake)
endif()
add_executable(trax-bench-timing BenchTiming.cpp)
target_link_libraries(trax-bench-timing PRIVATE trax_raycast_program trax_timing trax_scene)
target_compile_definitions(trax-bench-timing PRIVATE TRAX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_custom_target(bench-timing COMMAND trax-bench-timing DEPENDS trax-bench-timing USES_TERMINAL)
# The trax-cc-built ray caster (samples/CMakeLists.txt), when this build has trax-cc.
if(TARGET cornell)
  add_dependencies(trax-bench-timing cornell)
  target_compile_definitions(trax-bench-timing PRIVATE
    TRAX_CORNELL_ELF="$<TARGET_PROPERTY:cornell,TRAX_OUTPUT>")
endif()
