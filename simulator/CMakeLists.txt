# The memory-image library is shared by trax-sim and by --host programs.
add_library(trax_memory INTERFACE)
target_include_directories(trax_memory INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/memory/include ${CMAKE_SOURCE_DIR}/runtime/include)
