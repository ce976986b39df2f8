# lit runs the FileCheck tests in this directory against the tools in build/bin.
find_program(TRAX_LIT NAMES lit lit.py PATHS /usr/lib/llvm-19/build/utils/lit NO_DEFAULT_PATH)
if(NOT TRAX_LIT)
  find_program(TRAX_LIT NAMES lit REQUIRED)
endif()
# Sanitizer builds (TRAX_SANITIZE, TRAX_FUZZ): libTRaX.so is instrumented, so stock llc (%llc)
# can load it only with the sanitizer runtime preloaded (docs/reliability.md).
set(TRAX_SANITIZER_PRELOAD "")
if(TRAX_SANITIZE OR TRAX_FUZZ)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(trax_sanitizer_runtimes libclang_rt.asan-x86_64.so) # UBSan's handlers included
  else()
    set(trax_sanitizer_runtimes libasan.so libubsan.so)
  endif()
  foreach(rt ${trax_sanitizer_runtimes})
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${rt}
                    OUTPUT_VARIABLE rt_path OUTPUT_STRIP_TRAILING_WHITESPACE)
    string(APPEND TRAX_SANITIZER_PRELOAD " ${rt_path}")
  endforeach()
  string(STRIP "${TRAX_SANITIZER_PRELOAD}" TRAX_SANITIZER_PRELOAD)
endif()
configure_file(lit.site.cfg.py.in ${CMAKE_CURRENT_BINARY_DIR}/lit.site.cfg.py @ONLY)
add_test(NAME lit
         COMMAND Python3::Interpreter ${TRAX_LIT} -sv ${CMAKE_CURRENT_BINARY_DIR})
