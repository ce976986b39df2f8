# Source locations from DWARF (libLLVM's reader) for trax-sim's fault reports, and later the
# profiler. Only the .cpp files include LLVM headers.
add_library(trax_debuginfo STATIC SourceMap.cpp SourceLookups.cpp FaultLocation.cpp)
target_include_directories(trax_debuginfo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(trax_debuginfo SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS})
separate_arguments(trax_debuginfo_llvm_defs NATIVE_COMMAND ${LLVM_DEFINITIONS})
target_compile_definitions(trax_debuginfo PRIVATE ${trax_debuginfo_llvm_defs})
target_link_libraries(trax_debuginfo PUBLIC trax_sim PRIVATE LLVM)
add_subdirectory(${CMAKE_SOURCE_DIR}/tests/debuginfo ${CMAKE_BINARY_DIR}/tests/debuginfo)
