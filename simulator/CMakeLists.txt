# The memory-image library is shared by trax-sim and by --host programs.
add_library(trax_memory INTERFACE)
target_include_directories(trax_memory INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/memory/include ${CMAKE_SOURCE_DIR}/runtime/include)

# The `print` formatter, standalone so that --host programs print the same bytes.
add_library(trax_format STATIC format/Format.cpp)
target_include_directories(trax_format PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/format/include)
set_target_properties(trax_format PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Decoding, encoding and disassembly, generated from docs/isa.csv.
add_library(trax_isa STATIC isa/Isa.cpp isa/Disassembler.cpp)
target_include_directories(trax_isa PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/isa/include)
target_link_libraries(trax_isa PUBLIC trax_isa_headers)
set_target_properties(trax_isa PROPERTIES POSITION_INDEPENDENT_CODE ON)
