# What the host tests of the runtime's ray-tracing headers (tests/rt,
# tests/stress) share: RtTestSupport.h, the host-runtime symbols the headers
# reach (HostMemoryForTests.cpp), and how they are compiled: the headers' host
# flavour with TRaX's rounding (TRAX_HOST, no FMA contraction), as trax-sim
# computes.
if(NOT TARGET trax_scene)
  return()
endif()
add_library(trax_rt_test_support STATIC HostMemoryForTests.cpp)
target_include_directories(trax_rt_test_support PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/runtime/include)
target_compile_definitions(trax_rt_test_support PUBLIC TRAX_HOST=1
  TRAX_NO_GLOBAL_MATH=1)
target_compile_options(trax_rt_test_support PUBLIC -ffp-contract=off)
target_link_libraries(trax_rt_test_support PUBLIC trax_scene)
