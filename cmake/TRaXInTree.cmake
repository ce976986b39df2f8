# The in-tree trax-cc for trax_add_executable (TRaXFunctions.cmake), as the samples and the
# tests that build TRaX programs use it:
#
#   trax_use_in_tree_compiler([file ...])
#
# sets in the caller's scope TRAX_CC (trax-cc), TRAX_CC_DEPENDS (trax-cc, the runtime
# bitcode, the --host library, every runtime header and the files given; the backend and
# linker when they are built) and TRAX_IN_TREE_NO_TRAX (NO_TRAX while no backend or linker
# is built, else empty: pass it to trax_add_executable).
include(${CMAKE_CURRENT_LIST_DIR}/TRaXFunctions.cmake)

macro(trax_use_in_tree_compiler)
  set(TRAX_CC $<TARGET_FILE:trax-cc>)
  file(GLOB_RECURSE trax_in_tree_runtime_headers CONFIGURE_DEPENDS
    ${CMAKE_SOURCE_DIR}/runtime/include/*)
  set(TRAX_CC_DEPENDS trax-cc trax_runtime trax_host ${trax_in_tree_runtime_headers}
    ${ARGN})
  set(TRAX_IN_TREE_NO_TRAX NO_TRAX)
  if(TARGET TRaX AND TARGET trax-ld)
    list(APPEND TRAX_CC_DEPENDS TRaX trax-ld)
    set(TRAX_IN_TREE_NO_TRAX)
  endif()
endmacro()
