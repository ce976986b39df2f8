# The run-time-against-error sweep of the ray-tracing samples (docs/accuracy.md):
# `ninja bench-accuracy` runs the full sweep (minutes); ctest runs the metric checks and a
# 3-point smoke sweep (seconds).
add_test(NAME accuracy-metrics
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_metrics.py)
set_tests_properties(accuracy-metrics PROPERTIES LABELS accuracy)

if(NOT (TARGET trax-cc AND TARGET trax-sim AND TARGET TRaX AND TARGET trax-ld))
  return()
endif()
set(trax_accuracy_depends trax-cc trax-sim TRaX trax-ld trax_runtime trax_host)
add_custom_target(bench-accuracy
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/sweep.py --build ${CMAKE_BINARY_DIR}
    --out ${CMAKE_CURRENT_BINARY_DIR}
  DEPENDS ${trax_accuracy_depends}
  COMMENT "accuracy sweep: ${CMAKE_CURRENT_BINARY_DIR}/accuracy.csv and accuracy.png"
  USES_TERMINAL VERBATIM)
add_test(NAME accuracy-sweep-smoke
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_smoke.py
    --build ${CMAKE_BINARY_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/smoke)
set_tests_properties(accuracy-sweep-smoke PROPERTIES LABELS accuracy TIMEOUT 300)
# The 60 dB goal: each ray-tracing sample's default (robust) build against its double
# reference at the sweep's sizes (about 15 s on a quiet machine: 5 compiles, 4 timing runs).
add_test(NAME accuracy-goal
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/sweep.py --build ${CMAKE_BINARY_DIR}
    --goal --no-flip --out ${CMAKE_CURRENT_BINARY_DIR}/goal)
set_tests_properties(accuracy-goal PROPERTIES LABELS accuracy TIMEOUT 600)
