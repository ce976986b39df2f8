# trax-ld: the TRaX static linker (docs/tools.md). Uses LLVM's ELF reader; CLI11 for options
# (CLI11 reports parse errors with exceptions, so this tool keeps them on).
find_package(CLI11 REQUIRED CONFIG)
add_executable(trax-ld
  main.cpp
  Linker.cpp
  InputReader.cpp
  Resolve.cpp
  GarbageCollect.cpp
  Layout.cpp
  Relocate.cpp
  Writer.cpp)
target_include_directories(trax-ld SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS})
separate_arguments(TRAX_LD_LLVM_DEFS NATIVE_COMMAND ${LLVM_DEFINITIONS})
target_compile_definitions(trax-ld PRIVATE ${TRAX_LD_LLVM_DEFS})
target_link_libraries(trax-ld PRIVATE LLVM CLI11::CLI11)
