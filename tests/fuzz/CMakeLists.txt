# Fuzz targets of the loaders (docs/robustness.md). With INVOC_FUZZ (clang) each links libFuzzer
# (-fsanitize=fuzzer) and scripts/ci-sanitize.sh fuzzes it for a minute on its seed corpus;
# otherwise each links replay_main.cc. In both builds CTest runs every target once over its
# seed corpus (corpus/<target>/) and its regression inputs (regressions/<target>/: every input
# a fuzz run ever found, kept after the fix). One target per file kind; scripts/ci-sanitize.sh
# lists the same names.
set(INVOC_FUZZ_TARGETS problem_file_fuzz model_file_fuzz urdf_fuzz cluster_file_fuzz
                       pipeline_file_fuzz synth_file_fuzz transfer_file_fuzz csv_fuzz
                       tum_kitchen_fuzz)
foreach(target ${INVOC_FUZZ_TARGETS})
  add_executable(${target} ${target}.cc)
  target_link_libraries(${target} PRIVATE invoc::dsl invoc::problems invoc::formulation)
  target_compile_definitions(${target} PRIVATE INVOC_SOURCE_DIR="${INVOC_ROOT}")
  if(INVOC_FUZZ)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${target} PRIVATE replay_main.cc)
  endif()
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  endif()
  # -runs=0: execute the inputs once and exit (libFuzzer); replay_main ignores the flags.
  add_test(NAME fuzz.replay.${target}
           COMMAND ${target} -runs=0 -rss_limit_mb=2048 -timeout=30 ${inputs})
  set_tests_properties(fuzz.replay.${target} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
