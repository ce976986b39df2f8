# bench-compile: trax-cc's compile time on the spheres sample (run: ninja bench-compile).
if(NOT TARGET trax-cc)
  return()
endif()
find_package(benchmark REQUIRED)
add_executable(trax_compile_bench CompileBench.cpp)
target_compile_definitions(trax_compile_bench PRIVATE
  TRAX_CC="$<TARGET_FILE:trax-cc>"
  TRAX_SPHERES="${CMAKE_SOURCE_DIR}/samples/spheres/spheres.cpp")
target_link_libraries(trax_compile_bench PRIVATE benchmark::benchmark)
add_custom_target(bench-compile
  COMMAND trax_compile_bench
  DEPENDS trax_compile_bench trax-cc trax_runtime trax_host
  USES_TERMINAL)
