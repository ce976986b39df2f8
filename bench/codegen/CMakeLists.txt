# bench-codegen: static instruction counts and spills per function, TRaX against llc-19's
# riscv32 (rv32imf) on the same IR (bench/codegen/compare.py; run: ninja bench-codegen),
# then the samples' own IR against rv32imf (samples_rv32.py), the spill code in the
# samples' loops (loop_spills.py) and the GLM sample's dynamic instruction count on trax-sim
# against its twin on the runtime's own types (glm_vs_native.py). --check makes them fail
# when TRaX needs more instructions than rv32imf for a kernel or a function of a sample,
# spills inside a kernel's loop, spills or reloads in a loop holding a sample's ray tests, or
# GLM needs over 5% more instructions than the runtime's types; the sample checks are ctests.
if(NOT TARGET trax-llc)
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_custom_target(bench-codegen
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/compare.py
          --build ${CMAKE_BINARY_DIR} --check
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/samples_rv32.py
          --build ${CMAKE_BINARY_DIR} --check
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/loop_spills.py
          --build ${CMAKE_BINARY_DIR} --check
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/glm_vs_native.py
          --build ${CMAKE_BINARY_DIR} --check
  DEPENDS trax-llc trax-cc trax-sim
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  USES_TERMINAL)

if(TARGET trax-cc)
  add_test(NAME codegen-sample-loop-spills
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/loop_spills.py
                   --build ${CMAKE_BINARY_DIR} --check)
  add_test(NAME codegen-samples-vs-rv32
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/samples_rv32.py
                   --build ${CMAKE_BINARY_DIR} --check)
  if(TARGET trax-sim)
    add_test(NAME codegen-glm-vs-native
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/glm_vs_native.py
                     --build ${CMAKE_BINARY_DIR} --check)
  endif()
endif()
