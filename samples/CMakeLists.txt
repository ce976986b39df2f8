# The samples, each built with trax-cc for TRaX (when the backend and linker are built) and
# for --host, and run by a test (tests/driver/run_sample.py): host output and image checked
# against expectations, and the trax-sim image compared with the host image.
if(NOT TARGET trax-cc)
  return()
endif()
include(${CMAKE_SOURCE_DIR}/cmake/TRaXInTree.cmake)
trax_use_in_tree_compiler()

set(trax_samples helloworld gradient mandelbrot spheres spheres-many cornell pathtracer)
# A course-style ray tracer on GLM and the standard headers (classes, virtual intersect).
list(APPEND trax_samples glm-raytracer)
foreach(sample ${trax_samples})
  trax_add_executable(${sample} SOURCES ${sample}/${sample}.cpp HOST ${TRAX_IN_TREE_NO_TRAX})
  set(sim_args)
  if(NOT TRAX_IN_TREE_NO_TRAX AND TARGET trax-sim)
    set(sim_args --program $<TARGET_PROPERTY:${sample},TRAX_OUTPUT> --sim $<TARGET_FILE:trax-sim>)
  endif()
  add_test(NAME sample-${sample}
    COMMAND Python3::Interpreter ${CMAKE_SOURCE_DIR}/tests/driver/run_sample.py ${sample}
      --host-program $<TARGET_PROPERTY:${sample}-host,TRAX_OUTPUT> ${sim_args}
      --work-dir ${CMAKE_CURRENT_BINARY_DIR}/${sample}-run
      --expected ${CMAKE_CURRENT_SOURCE_DIR}/${sample}/expected.txt
    # Scene files named in expected.txt's args are relative to the sample's directory.
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${sample})
endforeach()

# glm-raytracer's twin on the runtime's own Vector/Point/Color, for
# bench/codegen/glm_vs_native.py: built and checked (trax-sim = --host) like a sample.
trax_add_executable(glm-raytracer-native SOURCES glm-raytracer/glm-raytracer-native.cpp
  HOST ${TRAX_IN_TREE_NO_TRAX})
set(sim_args)
if(NOT TRAX_IN_TREE_NO_TRAX AND TARGET trax-sim)
  set(sim_args --program $<TARGET_PROPERTY:glm-raytracer-native,TRAX_OUTPUT>
    --sim $<TARGET_FILE:trax-sim>)
endif()
add_test(NAME sample-glm-raytracer-native
  COMMAND Python3::Interpreter ${CMAKE_SOURCE_DIR}/tests/driver/run_sample.py
    glm-raytracer-native
    --host-program $<TARGET_PROPERTY:glm-raytracer-native-host,TRAX_OUTPUT> ${sim_args}
    --work-dir ${CMAKE_CURRENT_BINARY_DIR}/glm-raytracer-native-run
    --expected ${CMAKE_CURRENT_SOURCE_DIR}/glm-raytracer/expected-native.txt
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/glm-raytracer)
