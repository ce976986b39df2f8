# trax-llc: LLVM IR to TRaX assembly or ELF object, over the TRaX TargetMachine.
add_executable(trax-llc trax-llc.cpp)
target_link_libraries(trax-llc PRIVATE TRaX)
target_compile_options(trax-llc PRIVATE -fno-exceptions)
