# The TRaX LLVM backend, built out of tree against Debian's LLVM 19 as one shared library,
# libTRaX.so: linked by the TRaX tools, and loadable into stock llc with -load (a static
# constructor registers the target).
list(APPEND CMAKE_MODULE_PATH ${LLVM_CMAKE_DIR})
include(AddLLVM)
set(LLVM_TABLEGEN_EXE ${LLVM_TOOLS_BINARY_DIR}/llvm-tblgen)
include(TableGen)

include_directories(${LLVM_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR}
                    ${CMAKE_CURRENT_BINARY_DIR})
separate_arguments(TRAX_LLVM_DEFINITIONS NATIVE_COMMAND ${LLVM_DEFINITIONS})

# Instruction definitions generated from the ISA table.
set(TRAX_GEN_INSTR_TD ${CMAKE_CURRENT_BINARY_DIR}/TRaXGenInstrDefs.td)
add_custom_command(
  OUTPUT ${TRAX_GEN_INSTR_TD}
  COMMAND Python3::Interpreter ${TRAX_ISAGEN} --table ${TRAX_ISA_TABLE} --td ${TRAX_GEN_INSTR_TD}
  DEPENDS ${TRAX_ISA_TABLE} ${TRAX_ISAGEN}
  COMMENT "Generating TableGen instruction definitions from docs/isa.csv")

set(LLVM_TARGET_DEFINITIONS TRaX.td)
set(TRAX_TD_DEPENDS ${TRAX_GEN_INSTR_TD})
tablegen(LLVM TRaXGenRegisterInfo.inc -gen-register-info DEPENDS ${TRAX_TD_DEPENDS})
tablegen(LLVM TRaXGenInstrInfo.inc -gen-instr-info DEPENDS ${TRAX_TD_DEPENDS})
tablegen(LLVM TRaXGenAsmWriter.inc -gen-asm-writer DEPENDS ${TRAX_TD_DEPENDS})
tablegen(LLVM TRaXGenDAGISel.inc -gen-dag-isel DEPENDS ${TRAX_TD_DEPENDS})
tablegen(LLVM TRaXGenCallingConv.inc -gen-callingconv DEPENDS ${TRAX_TD_DEPENDS})
tablegen(LLVM TRaXGenSubtargetInfo.inc -gen-subtarget DEPENDS ${TRAX_TD_DEPENDS})
tablegen(LLVM TRaXGenMCCodeEmitter.inc -gen-emitter DEPENDS ${TRAX_TD_DEPENDS})
# The asm parser and disassembler directories (MCTOOLS) add their own tablegen() calls to
# this variable's list through the parent scope; they see the same include paths.
add_public_tablegen_target(TRaXCommonTableGen)

# AsmParser/ and Disassembler/ each define an OBJECT library TRaX<dir> that goes into
# libTRaX.so; the target registration calls LLVMInitializeTRaX<dir>() when present.
set(TRAX_OPTIONAL_COMPONENTS)
foreach(sub AsmParser Disassembler)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
    if(TARGET TRaX${sub})
      list(APPEND TRAX_OPTIONAL_COMPONENTS ${sub})
    endif()
  endif()
endforeach()

add_library(TRaX SHARED
  TargetInfo/TRaXTargetInfo.cpp
  MCTargetDesc/TRaXAsmBackend.cpp
  MCTargetDesc/TRaXELFObjectWriter.cpp
  MCTargetDesc/TRaXELFStreamer.cpp
  MCTargetDesc/TRaXInstPrinter.cpp
  MCTargetDesc/TRaXMCAsmInfo.cpp
  MCTargetDesc/TRaXMCCodeEmitter.cpp
  MCTargetDesc/TRaXMCExpr.cpp
  MCTargetDesc/TRaXMCTargetDesc.cpp
  TRaXAliasAnalysis.cpp
  TRaXAsmPrinter.cpp
  TRaXFrameLowering.cpp
  TRaXInlineAsmCheck.cpp
  TRaXInlineAsmConstraints.cpp
  TRaXInstrInfo.cpp
  TRaXISelDAGToDAG.cpp
  TRaXISelLowering.cpp
  TRaXRegisterInfo.cpp
  TRaXSplitAroundLoops.cpp
  TRaXSubtarget.cpp
  TRaXTargetMachine.cpp
  TRaXRegistration.cpp
)
foreach(sub ${TRAX_OPTIONAL_COMPONENTS})
  target_sources(TRaX PRIVATE $<TARGET_OBJECTS:TRaX${sub}>)
  string(TOUPPER ${sub} sub_upper)
  target_compile_definitions(TRaX PRIVATE TRAX_HAVE_${sub_upper}=1)
endforeach()
add_dependencies(TRaX TRaXCommonTableGen)
target_compile_definitions(TRaX PUBLIC ${TRAX_LLVM_DEFINITIONS})
target_compile_options(TRaX PRIVATE -fno-exceptions)
target_include_directories(TRaX PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}
                                       ${LLVM_INCLUDE_DIRS})
# The whole of LLVM comes from the one shared library, as it does for llc-19 itself, so
# loading libTRaX.so into llc shares its registries.
target_link_libraries(TRaX PUBLIC LLVM)
