# trax-sim --debug (docs/debugger.md): the command parser, DWARF variables/frames (libLLVM),
# and the session that runs one thread of the machine under control.
add_library(trax_debugger STATIC Command.cpp ProgramInfo.cpp Session.cpp Run.cpp)
target_include_directories(trax_debugger PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(trax_debugger SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS})
separate_arguments(trax_debugger_llvm_defs NATIVE_COMMAND ${LLVM_DEFINITIONS})
target_compile_definitions(trax_debugger PRIVATE ${trax_debugger_llvm_defs})
target_link_libraries(trax_debugger PUBLIC trax_sim trax_debuginfo PRIVATE trax_isa LLVM)

# The command parser's unit tests (the sessions are lit tests: tests/lit/Debugger).
add_executable(trax-debugger-tests ${CMAKE_SOURCE_DIR}/tests/debugger/CommandTest.cpp)
target_link_libraries(trax-debugger-tests PRIVATE trax_debugger GTest::gtest_main)
gtest_discover_tests(trax-debugger-tests DISCOVERY_TIMEOUT 60)
