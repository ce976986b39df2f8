cmake_minimum_required(VERSION 3.25)
project(TRaX VERSION 0.1.0 LANGUAGES C CXX)

# The TRaX toolchain: trax-cc (clang 19 + an out-of-tree LLVM backend), trax-sim, the runtime.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(TRAX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(TRAX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets (fuzz/, docs/reliability.md): clang only. Every target of such a build is
# instrumented for coverage and ASan+UBSan, so the fuzzers see the parsers' branches.
option(TRAX_FUZZ "Build the libFuzzer targets (clang only) and their timed ctest runs" OFF)
if(TRAX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TRAX_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-19)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(Threads REQUIRED)
find_package(LLVM 19.1 REQUIRED CONFIG HINTS /usr/lib/llvm-19/lib/cmake/llvm)
message(STATUS "LLVM ${LLVM_PACKAGE_VERSION} from ${LLVM_DIR}")
set(TRAX_LLVM_TOOLS_DIR ${LLVM_TOOLS_BINARY_DIR})

# The standard library of TRaX code (docs/runtime.md "Standard library"): LLVM's libc++ 19
# headers (Debian libc++-19-dev), picolibc's C headers (Debian picolibc-riscv64-unknown-elf;
# TRaX builds only) and GLM, seen through a folder that holds nothing but glm/ so that the
# host's C headers beside it in /usr/include stay out of TRaX code.
find_path(TRAX_LIBCXX_INCLUDE __config_site PATHS ${LLVM_LIBRARY_DIR}/../include/c++/v1
          /usr/lib/llvm-19/include/c++/v1 NO_DEFAULT_PATH REQUIRED)
find_path(TRAX_C_LIBRARY_INCLUDE picolibc.h PATHS /usr/lib/picolibc/riscv64-unknown-elf/include
          NO_DEFAULT_PATH REQUIRED)
find_path(TRAX_GLM_PARENT glm/glm.hpp REQUIRED)
set(TRAX_GLM_INCLUDE ${CMAKE_BINARY_DIR}/lib/trax/glm-include)
file(MAKE_DIRECTORY ${TRAX_GLM_INCLUDE})
file(CREATE_LINK ${TRAX_GLM_PARENT}/glm ${TRAX_GLM_INCLUDE}/glm SYMBOLIC)
install(DIRECTORY ${TRAX_GLM_INCLUDE} DESTINATION lib/trax)

enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)

# The ISA table is the single source of truth; everything that decodes, encodes or prints
# instructions includes the generated X-macro list.
set(TRAX_ISA_TABLE ${CMAKE_SOURCE_DIR}/docs/isa.csv)
set(TRAX_ISAGEN ${CMAKE_SOURCE_DIR}/scripts/isagen.py)
set(TRAX_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_command(
  OUTPUT ${TRAX_GENERATED_DIR}/trax/Instructions.inc
  COMMAND Python3::Interpreter ${TRAX_ISAGEN} --table ${TRAX_ISA_TABLE}
          --cxx ${TRAX_GENERATED_DIR}/trax/Instructions.inc
  DEPENDS ${TRAX_ISA_TABLE} ${TRAX_ISAGEN}
  COMMENT "Generating the instruction list from docs/isa.csv")
add_custom_target(trax_isa_gen DEPENDS ${TRAX_GENERATED_DIR}/trax/Instructions.inc)
add_library(trax_isa_headers INTERFACE)
target_include_directories(trax_isa_headers INTERFACE ${TRAX_GENERATED_DIR})
add_dependencies(trax_isa_headers trax_isa_gen)

# The benchmarks are run by hand; the sanitizer build (scripts/sanitize.sh) leaves them out
# to keep CI within its time.
option(TRAX_BENCHMARKS "Build the benchmarks in bench/" ON)

# Components; each directory owns its targets and its tests.
foreach(dir simulator compiler runtime cmake samples tests bench fuzz)
  if(dir STREQUAL "bench" AND NOT TRAX_BENCHMARKS)
    continue()
  endif()
  if(EXISTS ${CMAKE_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
