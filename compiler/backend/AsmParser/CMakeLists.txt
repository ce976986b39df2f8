# TRaXAsmParser: assembly to MCInst, linked into libTRaX.so (see ../CMakeLists.txt).
set(LLVM_TARGET_DEFINITIONS ${CMAKE_CURRENT_SOURCE_DIR}/../TRaX.td)
tablegen(LLVM TRaXGenAsmMatcher.inc -gen-asm-matcher DEPENDS ${TRAX_TD_DEPENDS})
add_public_tablegen_target(TRaXAsmParserTableGen)

add_library(TRaXAsmParser OBJECT TRaXAsmParser.cpp)
add_dependencies(TRaXAsmParser TRaXAsmParserTableGen TRaXCommonTableGen)
set_target_properties(TRaXAsmParser PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_definitions(TRaXAsmParser PRIVATE ${TRAX_LLVM_DEFINITIONS})
target_compile_options(TRaXAsmParser PRIVATE -fno-exceptions)
target_include_directories(TRaXAsmParser PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..
                           ${CMAKE_CURRENT_BINARY_DIR}/.. ${CMAKE_CURRENT_BINARY_DIR}
                           ${LLVM_INCLUDE_DIRS})
