# Scene benchmarks: BVH build speed and quality, scene start-up time and memory with and
# without the slot mask, on procedurally generated models of 1M+ triangles.
find_package(benchmark REQUIRED)
find_package(TBB REQUIRED)
add_executable(trax_scene_bench BvhBench.cpp SceneStartupBench.cpp ProceduralModels.cpp)
target_link_libraries(trax_scene_bench PRIVATE trax_scene benchmark::benchmark_main TBB::tbb)
