# TRaXDisassembler: instruction words to MCInst, linked into libTRaX.so (see ../CMakeLists.txt).
set(LLVM_TARGET_DEFINITIONS ${CMAKE_CURRENT_SOURCE_DIR}/../TRaX.td)
tablegen(LLVM TRaXGenDisassemblerTables.inc -gen-disassembler DEPENDS ${TRAX_TD_DEPENDS})
add_public_tablegen_target(TRaXDisassemblerTableGen)

add_library(TRaXDisassembler OBJECT TRaXDisassembler.cpp)
add_dependencies(TRaXDisassembler TRaXDisassemblerTableGen TRaXCommonTableGen)
set_target_properties(TRaXDisassembler PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_definitions(TRaXDisassembler PRIVATE ${TRAX_LLVM_DEFINITIONS})
target_compile_options(TRaXDisassembler PRIVATE -fno-exceptions)
target_include_directories(TRaXDisassembler PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..
                           ${CMAKE_CURRENT_BINARY_DIR}/.. ${CMAKE_CURRENT_BINARY_DIR}
                           ${LLVM_INCLUDE_DIRS})
