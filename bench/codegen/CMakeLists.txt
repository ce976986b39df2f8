# bench-codegen: static instruction counts and spills per function, TRaX against llc-19's
# riscv32 (rv32imf) on the same IR (bench/codegen/compare.py; run: ninja bench-codegen).
# --check makes it fail when TRaX +fma needs more instructions than rv32imf for a kernel
# or spills inside a loop.
if(NOT TARGET trax-llc)
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_custom_target(bench-codegen
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/compare.py
          --build ${CMAKE_BINARY_DIR} --check
  DEPENDS trax-llc
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  USES_TERMINAL)
