# trax-objdump: disassembler and object inspector (docs/tools.md), on libTRaX.so's MC layer.
if(TARGET TRaX)
  find_package(CLI11 REQUIRED CONFIG)
  add_executable(trax-objdump trax-objdump.cpp)
  separate_arguments(TRAX_OBJDUMP_LLVM_DEFS NATIVE_COMMAND ${LLVM_DEFINITIONS})
  target_compile_definitions(trax-objdump PRIVATE ${TRAX_OBJDUMP_LLVM_DEFS})
  target_include_directories(trax-objdump SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS})
  target_link_libraries(trax-objdump PRIVATE TRaX LLVM CLI11::CLI11)
endif()
