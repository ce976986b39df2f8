# The source-level profiler behind trax-sim --profile (docs/profiler.md): an instruction
# observer that follows calls per thread, and the reports built through trax_debuginfo.
add_library(trax_profile STATIC Collector.cpp Profile.cpp Writers.cpp Session.cpp)
target_include_directories(trax_profile PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(trax_profile PUBLIC trax_sim trax_debuginfo trax_timing
  PRIVATE nlohmann_json::nlohmann_json)
add_subdirectory(${CMAKE_SOURCE_DIR}/tests/profile ${CMAKE_BINARY_DIR}/tests/profile)
