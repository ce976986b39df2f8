# trax-as: the TRaX assembler (docs/tools.md), on the backend's MC layer (libTRaX.so).
if(TARGET TRaX)
  find_package(CLI11 REQUIRED CONFIG)
  add_executable(trax-as trax-as.cpp)
  separate_arguments(TRAX_AS_LLVM_DEFS NATIVE_COMMAND ${LLVM_DEFINITIONS})
  target_compile_definitions(trax-as PRIVATE ${TRAX_AS_LLVM_DEFS})
  target_include_directories(trax-as SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS})
  target_link_libraries(trax-as PRIVATE TRaX LLVM CLI11::CLI11)
endif()
