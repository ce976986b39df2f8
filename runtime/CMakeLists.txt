# The TRaX runtime: trax.hpp (header-only API), the runtime bitcode that trax-cc links into
# every program (libtrax_rt.bc: start-up code, memcpy/memset, math), and the --host runtime
# (libtrax_host.so) that `trax-cc --host` programs link.
set(trax_runtime_sources lib/start.cpp lib/memory.cpp lib/math.cpp lib/int64.cpp)
file(GLOB_RECURSE trax_runtime_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/*)

# Bitcode, compiled by trax-cc itself (the same rules and target as user code).
if(TARGET trax-cc)
  set(trax_rt_bc ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/trax/libtrax_rt.bc)
  set(trax_rt_parts)
  foreach(src ${trax_runtime_sources})
    get_filename_component(name ${src} NAME_WE)
    set(part ${CMAKE_CURRENT_BINARY_DIR}/bitcode/${name}.bc)
    add_custom_command(OUTPUT ${part}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/bitcode
      COMMAND trax-cc -c -emit-llvm -O2 ${CMAKE_CURRENT_SOURCE_DIR}/${src} -o ${part}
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
add_library(trax_host SHARED host/HostMachine.cpp host/HostMain.cpp lib/math.cpp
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
install(TARGETS trax_host LIBRARY DESTINATION lib)
