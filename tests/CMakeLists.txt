# Compiler tests (lit + FileCheck) run as one ctest entry; unit tests live beside each component
# under tests/<component>/.
add_subdirectory(lit)
foreach(dir sim backend driver runtime scene common rt timing stress e2e)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
