# trax_add_executable(): build a TRaX program with trax-cc, for trax-sim and (HOST) natively.
#
#   trax_add_executable(<name> SOURCES a.cpp [b.cpp ...] [HOST] [NO_TRAX]
#                       [OPTIONS -O3 -DFOO ...] [DEPENDS ...] [OUTPUT_DIRECTORY dir])
#
# Produces <dir>/<name> (a TRaX ELF executable, target <name>; dir defaults to
# ${CMAKE_CURRENT_BINARY_DIR}/bin) and, with HOST, <dir>/<name>-host (target <name>-host),
# which takes trax-sim's options (--width, --height, -o, scene options) and writes the same
# image. NO_TRAX skips the TRaX build (e.g. while no backend is built). The target property
# TRAX_OUTPUT holds the path. Both rebuild when a source or a header they include changes
# (trax-cc -MD writes <output>.d; CMake's DEPFILE, Ninja and Makefile generators).
#
# Uses TRAX_CC (the trax-cc executable) and TRAX_CC_DEPENDS (targets/files to depend on).
function(trax_add_executable name)
  cmake_parse_arguments(ARG "HOST;NO_TRAX" "OUTPUT_DIRECTORY" "SOURCES;OPTIONS;DEPENDS" ${ARGN})
  if(NOT ARG_OUTPUT_DIRECTORY)
    # Not the current binary directory itself: the targets' names live there.
    set(ARG_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bin)
  endif()
  file(MAKE_DIRECTORY ${ARG_OUTPUT_DIRECTORY})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "trax_add_executable(${name}): no SOURCES")
  endif()
  if(NOT TRAX_CC)
    message(FATAL_ERROR "trax_add_executable(${name}): TRAX_CC is not set (find_package(TRaX))")
  endif()
  set(sources)
  foreach(src ${ARG_SOURCES})
    get_filename_component(abs ${src} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    list(APPEND sources ${abs})
  endforeach()
  set(depends ${sources} ${TRAX_CC_DEPENDS} ${ARG_DEPENDS})

  # trax-cc writes the headers each build read into <output>.d (-MD, system headers
  # included so that a new toolchain's headers rebuild too); Ninja and Makefiles then
  # rebuild when one changes (DEPFILE).
  if(NOT ARG_NO_TRAX)
    set(out ${ARG_OUTPUT_DIRECTORY}/${name})
    add_custom_command(OUTPUT ${out}
      COMMAND ${TRAX_CC} ${ARG_OPTIONS} ${sources} -o ${out} -MD -MF ${out}.d
      DEPENDS ${depends}
      DEPFILE ${out}.d
      COMMENT "trax-cc: ${name}"
      COMMAND_EXPAND_LISTS VERBATIM)
    add_custom_target(${name} ALL DEPENDS ${out})
    set_target_properties(${name} PROPERTIES TRAX_OUTPUT ${out})
  endif()
  if(ARG_HOST)
    set(host ${ARG_OUTPUT_DIRECTORY}/${name}-host)
    add_custom_command(OUTPUT ${host}
      COMMAND ${TRAX_CC} --host ${ARG_OPTIONS} ${sources} -o ${host} -MD -MF ${host}.d
      DEPENDS ${depends}
      DEPFILE ${host}.d
      COMMENT "trax-cc --host: ${name}-host"
      COMMAND_EXPAND_LISTS VERBATIM)
    add_custom_target(${name}-host ALL DEPENDS ${host})
    set_target_properties(${name}-host PROPERTIES TRAX_OUTPUT ${host})
  endif()
endfunction()
