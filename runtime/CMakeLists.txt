# The TRaX runtime: trax.hpp (header-only API), the runtime bitcode that trax-cc links into
# every program (libtrax_rt.bc: start-up code, memcpy/memset, math), and the --host runtime
# (libtrax_host.so) that `trax-cc --host` programs link.
# The C and C++ library functions TRaX code calls (docs/runtime.md "Standard library"): the ones
# whose results a host C library would not reproduce (math, qsort, rand) are in --host builds
# too; the rest only on TRaX (the host's compute the same).
set(trax_libc_both_sources lib/cmath.cpp lib/fma.cpp lib/special.cpp lib/qsort.cpp lib/rand.cpp)
set(trax_runtime_sources lib/start.cpp lib/memory.cpp lib/math.cpp lib/int64.cpp lib/format.cpp
  ${trax_libc_both_sources} lib/cstring.cpp lib/cstdlib.cpp lib/strtof.cpp lib/cstdio.cpp lib/cxxabi.cpp)
file(GLOB_RECURSE trax_runtime_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/*
  ${CMAKE_CURRENT_SOURCE_DIR}/std/include/*)

# Bitcode, compiled by trax-cc itself (the same rules and target as user code).
if(TARGET trax-cc)
  set(trax_rt_bc ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/trax/libtrax_rt.bc)
  set(trax_rt_parts)
  foreach(src ${trax_runtime_sources})
    get_filename_component(name ${src} NAME_WE)
    set(part ${CMAKE_CURRENT_BINARY_DIR}/bitcode/${name}.bc)
    add_custom_command(OUTPUT ${part}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/bitcode
      COMMAND trax-cc -c -emit-llvm -O2 -Wno-trax-mutable-global ${CMAKE_CURRENT_SOURCE_DIR}/${src} -o ${part}
      DEPENDS trax-cc ${CMAKE_CURRENT_SOURCE_DIR}/${src} ${trax_runtime_headers}
      COMMENT "Compiling the TRaX runtime: ${src}")
    list(APPEND trax_rt_parts ${part})
  endforeach()
  add_custom_command(OUTPUT ${trax_rt_bc}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/trax
    COMMAND ${LLVM_TOOLS_BINARY_DIR}/llvm-link -o ${trax_rt_bc} ${trax_rt_parts}
    DEPENDS ${trax_rt_parts}
    COMMENT "Linking the TRaX runtime bitcode")
  add_custom_target(trax_runtime ALL DEPENDS ${trax_rt_bc})
  install(FILES ${trax_rt_bc} DESTINATION lib/trax)
endif()

# --host: the same API on host threads, built from the simulator's own memory-image, scene,
# formatter, float and image-writing code so that the host writes the same bytes.
find_package(CLI11 REQUIRED CONFIG)
# Debian 12's OpenImageIO CMake package names a missing OpenCV include directory: link the
# libraries directly.
find_library(TRAX_OIIO_LIBRARY OpenImageIO REQUIRED)
find_library(TRAX_OIIO_UTIL_LIBRARY OpenImageIO_Util REQUIRED)
add_library(trax_host SHARED host/HostMachine.cpp host/HostMain.cpp lib/math.cpp lib/format.cpp
  ${trax_libc_both_sources}
  ${CMAKE_SOURCE_DIR}/simulator/tools/trax-sim/ImageOutput.cpp)
target_include_directories(trax_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_SOURCE_DIR}/simulator/tools/trax-sim)
target_compile_definitions(trax_host PRIVATE TRAX_HOST=1)
# The host must round like TRaX: every operation once, no contraction into FMA.
target_compile_options(trax_host PRIVATE -ffp-contract=off -fno-math-errno)
# A shared library so that `trax-cc --host` links one library; the simulator's static
# libraries it contains must then be position independent.
set_target_properties(trax_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(trax_host PRIVATE trax_sim trax_format trax_memory CLI11::CLI11
  ${TRAX_OIIO_LIBRARY} ${TRAX_OIIO_UTIL_LIBRARY} Threads::Threads)
# Scene parts come from the scene library once it offers addSceneParts (trax-sim's sequence).
set(trax_scene_header ${CMAKE_SOURCE_DIR}/simulator/scene/include/trax/scene/SceneMemory.h)
set(trax_scene_api)
if(EXISTS ${trax_scene_header})
  file(STRINGS ${trax_scene_header} trax_scene_api REGEX "addSceneParts")
endif()
if(TARGET trax_scene AND trax_scene_api)
  target_compile_definitions(trax_host PRIVATE TRAX_HOST_WITH_SCENE=1)
  target_link_libraries(trax_host PRIVATE trax_scene)
endif()

# Flags a --host program needs to link this library (a sanitizer build of the tree makes an
# instrumented libtrax_host.so, whose programs need the sanitizer runtime too).
set(trax_host_flags)
if(TRAX_SANITIZE OR TRAX_FUZZ)
  set(trax_host_flags "-fsanitize=address,undefined")
endif()
file(WRITE ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/trax/host-flags.txt "${trax_host_flags}\n")
install(FILES ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/trax/host-flags.txt DESTINATION lib/trax)

install(DIRECTORY include/ DESTINATION include/trax-runtime)
install(DIRECTORY std/include/ DESTINATION include/trax-runtime/std)
install(TARGETS trax_host LIBRARY DESTINATION lib)

# --host programs: libc++'s compiled parts under the TRaX configuration (host_libcxx.cpp).
set(trax_host_libcxx ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/trax/host-libcxx.o)
add_custom_command(OUTPUT ${trax_host_libcxx}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/trax
  COMMAND ${LLVM_TOOLS_BINARY_DIR}/clang++ -std=c++20 -O2 -fPIC -c -nostdinc++
          -isystem ${CMAKE_CURRENT_SOURCE_DIR}/std/include -isystem ${TRAX_LIBCXX_INCLUDE}
          ${CMAKE_CURRENT_SOURCE_DIR}/lib/host_libcxx.cpp -o ${trax_host_libcxx}
  DEPENDS lib/host_libcxx.cpp lib/SortInstances.inc std/include/__config_site
  COMMENT "Compiling libc++'s parts for --host programs")
add_custom_target(trax_host_libcxx ALL DEPENDS ${trax_host_libcxx})
install(FILES ${trax_host_libcxx} DESTINATION lib/trax)

# --- libtrax_rt.a: the runtime as TRaX ELF objects (docs/driver.md "Objects and assembly") ---
# For programs linked from objects rather than as a whole program (`trax-cc -S x.cpp; trax-as
# x.s -o x.o; trax-cc x.o`): trax-cc hands it to trax-ld after the objects. Each bitcode part
# above becomes one member (trax-llc), except start.cpp: elf_start.cpp's _start, which also
# runs the objects' .init_array constructors, takes its place. Every definition is made weak,
# so that an object defining one itself (the assembly of a whole program has _start, memcpy
# ...) wins instead of clashing. Needs the backend, so it is a target of its own.
if(TARGET trax-cc AND TARGET trax-llc)
  set(trax_rt_archive ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/trax/libtrax_rt.a)
  set(trax_rt_elf_start ${CMAKE_CURRENT_BINARY_DIR}/bitcode/elf_start.bc)
  add_custom_command(OUTPUT ${trax_rt_elf_start}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/bitcode
    COMMAND trax-cc -c -emit-llvm -O2 ${CMAKE_CURRENT_SOURCE_DIR}/lib/elf_start.cpp
      -o ${trax_rt_elf_start}
    DEPENDS trax-cc ${CMAKE_CURRENT_SOURCE_DIR}/lib/elf_start.cpp ${trax_runtime_headers}
    COMMENT "Compiling the TRaX runtime: lib/elf_start.cpp")
  set(trax_rt_objects)
  foreach(part ${trax_rt_parts} ${trax_rt_elf_start})
    get_filename_component(name ${part} NAME_WE)
    if(name STREQUAL "start")
      continue()
    endif()
    set(object ${CMAKE_CURRENT_BINARY_DIR}/objects/${name}.o)
    add_custom_command(OUTPUT ${object}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/objects
      COMMAND trax-llc -O2 -filetype=obj ${part} -o ${object}.strong
      COMMAND ${LLVM_TOOLS_BINARY_DIR}/llvm-objcopy --weaken ${object}.strong ${object}
      DEPENDS trax-llc ${part}
      COMMENT "Compiling the TRaX runtime object ${name}.o")
    list(APPEND trax_rt_objects ${object})
  endforeach()
  add_custom_command(OUTPUT ${trax_rt_archive}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/trax
    COMMAND ${CMAKE_COMMAND} -E rm -f ${trax_rt_archive}
    COMMAND ${LLVM_TOOLS_BINARY_DIR}/llvm-ar rcs ${trax_rt_archive} ${trax_rt_objects}
    DEPENDS ${trax_rt_objects}
    COMMENT "Archiving the TRaX runtime objects (libtrax_rt.a)")
  add_custom_target(trax_runtime_archive ALL DEPENDS ${trax_rt_archive})
  install(FILES ${trax_rt_archive} DESTINATION lib/trax)
endif()
