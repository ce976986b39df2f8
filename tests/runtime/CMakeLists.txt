# Runtime tests: the math library against host double (same source as the TRaX bitcode).
add_executable(trax_runtime_tests MathAccuracyTest.cpp ${CMAKE_SOURCE_DIR}/runtime/lib/math.cpp)
target_include_directories(trax_runtime_tests PRIVATE ${CMAKE_SOURCE_DIR}/runtime/include)
# Link-free use of the host declarations: math.cpp needs none of the host runtime.
target_compile_definitions(trax_runtime_tests PRIVATE TRAX_HOST=1 TRAX_NO_GLOBAL_MATH=1)
set_source_files_properties(${CMAKE_SOURCE_DIR}/runtime/lib/math.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno")
target_link_libraries(trax_runtime_tests PRIVATE GTest::gtest_main)
gtest_discover_tests(trax_runtime_tests)

# fmaf, the error and gamma functions, strtof and the rest of C99's float <math.h> (runtime/lib
# fma.cpp, special.cpp, strtof.cpp, cmath.cpp) against host references; TRAX_RUNTIME_TEST_NAMES
# gives them trax_c_* names, so that the host C library's stay the references.
add_executable(trax_special_math_tests SpecialMathTest.cpp ${CMAKE_SOURCE_DIR}/runtime/lib/fma.cpp
  ${CMAKE_SOURCE_DIR}/runtime/lib/special.cpp ${CMAKE_SOURCE_DIR}/runtime/lib/strtof.cpp
  ${CMAKE_SOURCE_DIR}/runtime/lib/cmath.cpp ${CMAKE_SOURCE_DIR}/runtime/lib/math.cpp)
target_include_directories(trax_special_math_tests PRIVATE ${CMAKE_SOURCE_DIR}/runtime/include)
target_compile_definitions(trax_special_math_tests PRIVATE TRAX_HOST=1 TRAX_NO_GLOBAL_MATH=1
  TRAX_RUNTIME_TEST_NAMES=1)
target_compile_options(trax_special_math_tests PRIVATE -ffp-contract=off -fno-math-errno)
target_link_libraries(trax_special_math_tests PRIVATE GTest::gtest_main)
gtest_discover_tests(trax_special_math_tests)

# snprintf's formatter (runtime/lib/format.cpp, built as for --host) against the simulator's
# printf formatter; the test stands in for the host runtime's print.
add_executable(trax_format_tests FormatWordsTest.cpp ${CMAKE_SOURCE_DIR}/runtime/lib/format.cpp)
target_include_directories(trax_format_tests PRIVATE ${CMAKE_SOURCE_DIR}/runtime/include)
target_compile_definitions(trax_format_tests PRIVATE TRAX_HOST=1)
target_link_libraries(trax_format_tests PRIVATE trax_format GTest::gtest_main)
gtest_discover_tests(trax_format_tests)
