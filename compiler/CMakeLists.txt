# The TRaX compiler: the LLVM backend (libTRaX.so) and the tools built on it.
add_subdirectory(backend)
# Each tool directory (trax-llc here; trax-as, trax-objdump, trax-ld from MCTOOLS) builds
# when it has a CMakeLists.txt.
file(GLOB trax_tool_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/tools/*)
foreach(dir ${trax_tool_dirs})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
