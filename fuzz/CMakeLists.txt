# Fuzz targets for every input parser (docs/reliability.md). Each target is one
# LLVMFuzzerTestOneInput; it is linked two ways:
#   trax-replay-<name>: with ReplayMain.cpp, in every build, to replay the seed corpus and the
#                       crash regressions as ordinary tests (tests/fuzz);
#   fuzz-<name>:        with libFuzzer, in a TRAX_FUZZ build (clang), for the timed runs.
# The replays of the two heavy targets (assembler: LLVM MC; trax-sim's command line: CLI11 and
# trax-sim's option sources) are built only in sanitizer and fuzz builds, to keep a plain build
# quick.
set(TRAX_FUZZ_SECONDS 15 CACHE STRING "Seconds each fuzz-<name> ctest test fuzzes for")

# `ninja trax-fuzzers` builds every replay and fuzzer (and only what they need).
add_custom_target(trax-fuzzers)

function(trax_fuzz_target name)
  cmake_parse_arguments(F "HEAVY" "" "SOURCES;LIBS" ${ARGN})
  if(F_HEAVY AND NOT (TRAX_SANITIZE OR TRAX_FUZZ))
    return()
  endif()
  add_executable(trax-replay-${name} ReplayMain.cpp ${F_SOURCES})
  add_dependencies(trax-fuzzers trax-replay-${name})
  target_link_libraries(trax-replay-${name} PRIVATE ${F_LIBS})
  target_include_directories(trax-replay-${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set_property(GLOBAL APPEND PROPERTY TRAX_FUZZ_NAMES ${name})
  if(TRAX_FUZZ)
    add_executable(fuzz-${name} ${F_SOURCES})
    add_dependencies(trax-fuzzers fuzz-${name})
    target_link_libraries(fuzz-${name} PRIVATE ${F_LIBS})
    target_include_directories(fuzz-${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(fuzz-${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz-${name} PRIVATE -fsanitize=fuzzer)
  endif()
endfunction()

trax_fuzz_target(elf SOURCES FuzzElfLoader.cpp LIBS trax_sim)
trax_fuzz_target(config SOURCES FuzzTimingConfig.cpp LIBS trax_timing)
trax_fuzz_target(obj SOURCES FuzzObjLoader.cpp LIBS trax_scene)
trax_fuzz_target(view SOURCES FuzzViewFile.cpp LIBS trax_scene)
trax_fuzz_target(light SOURCES FuzzLightFile.cpp LIBS trax_scene)

if(TARGET trax-sim)
  set(trax_sim_tool ${CMAKE_SOURCE_DIR}/simulator/tools/trax-sim)
  trax_fuzz_target(cli HEAVY
    SOURCES FuzzSimCli.cpp ${trax_sim_tool}/Options.cpp ${trax_sim_tool}/SceneCli.cpp
    LIBS trax_sim trax_timing_cli trax_scene)
  foreach(t trax-replay-cli fuzz-cli)
    if(TARGET ${t})
      target_include_directories(${t} PRIVATE ${trax_sim_tool})
    endif()
  endforeach()
endif()

# trax-sim --debug's commands, run as sessions on a fixed program with debug information.
if(TARGET trax_debugger)
  trax_fuzz_target(debug SOURCES FuzzDebugger.cpp LIBS trax_debugger)
  foreach(t trax-replay-debug fuzz-debug)
    if(TARGET ${t})
      target_compile_definitions(${t} PRIVATE
        TRAX_FUZZ_DEBUG_PROGRAM="${CMAKE_CURRENT_SOURCE_DIR}/data/debug-target.elf")
    endif()
  endforeach()
endif()

if(TARGET TRaX)
  separate_arguments(trax_fuzz_llvm_defs NATIVE_COMMAND ${LLVM_DEFINITIONS})
  trax_fuzz_target(asm HEAVY SOURCES FuzzAssembler.cpp LIBS TRaX LLVM)
  foreach(t trax-replay-asm fuzz-asm)
    if(TARGET ${t})
      target_compile_definitions(${t} PRIVATE ${trax_fuzz_llvm_defs})
      target_include_directories(${t} SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS})
    endif()
  endforeach()
endif()

add_subdirectory(${CMAKE_SOURCE_DIR}/tests/fuzz ${CMAKE_BINARY_DIR}/tests/fuzz)
