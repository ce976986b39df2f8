# lit runs the FileCheck tests in this directory against the tools in build/bin.
find_program(TRAX_LIT NAMES lit lit.py PATHS /usr/lib/llvm-19/build/utils/lit NO_DEFAULT_PATH)
if(NOT TRAX_LIT)
  find_program(TRAX_LIT NAMES lit REQUIRED)
endif()
configure_file(lit.site.cfg.py.in ${CMAKE_CURRENT_BINARY_DIR}/lit.site.cfg.py @ONLY)
add_test(NAME lit
         COMMAND Python3::Interpreter ${TRAX_LIT} -sv ${CMAKE_CURRENT_BINARY_DIR})
