# Replays of the fuzz seed corpora and crash regressions (every build), and the timed fuzzing
# runs (TRAX_FUZZ builds only, label `fuzz`). See docs/reliability.md.
get_property(names GLOBAL PROPERTY TRAX_FUZZ_NAMES)
# allow_user_poisoning=0: LLVM's BumpPtrAllocator poisons slab space from the instrumented code
# inlined into our files, while uninstrumented libLLVM allocates from the same slabs without
# unpoisoning: every MCExpr libLLVM creates would read as use-after-poison
# (fuzz/regressions/asm/, docs/reliability.md).
set(asan_options "ASAN_OPTIONS=allow_user_poisoning=0:detect_leaks=1")
set(fuzz_dir ${CMAKE_SOURCE_DIR}/fuzz)
foreach(name ${names})
  set(inputs ${fuzz_dir}/corpus/${name})
  if(EXISTS ${fuzz_dir}/regressions/${name})
    list(APPEND inputs ${fuzz_dir}/regressions/${name})
  endif()
  add_test(NAME fuzz-replay-${name} COMMAND trax-replay-${name} ${inputs})
  set_tests_properties(fuzz-replay-${name} PROPERTIES LABELS fuzz-replay TIMEOUT 120
                       ENVIRONMENT "${asan_options}")
  if(TRAX_FUZZ)
    # New inputs go to the build tree; the seeds in the repository are read only. Crashes are
    # written to fuzz-artifacts/<name>/ for adding to fuzz/regressions/<name>/.
    set(work ${CMAKE_BINARY_DIR}/fuzz-corpus/${name})
    set(artifacts ${CMAKE_BINARY_DIR}/fuzz-artifacts/${name}/)
    file(MAKE_DIRECTORY ${work} ${artifacts})
    set(dict)
    if(EXISTS ${fuzz_dir}/dict/${name}.dict)
      set(dict -dict=${fuzz_dir}/dict/${name}.dict)
    endif()
    add_test(NAME fuzz-${name}
             COMMAND fuzz-${name} -max_total_time=${TRAX_FUZZ_SECONDS} -timeout=10
                     -rss_limit_mb=2560 -print_final_stats=1 -artifact_prefix=${artifacts}
                     ${dict} ${work} ${inputs})
    set_tests_properties(fuzz-${name} PROPERTIES LABELS fuzz
                         TIMEOUT 600 ENVIRONMENT "${asan_options}")
  endif()
endforeach()
