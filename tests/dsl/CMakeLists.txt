invoc_test_executable(dsl_model_tests
  SOURCES model_loader_test.cc model_search_path_test.cc
  LIBS invoc::dsl)

# Problem files (dsl/problem_loader.h) and docs/dsl.md against the registries.
invoc_test_executable(dsl_problem_tests
  SOURCES problem_loader_test.cc docs_test.cc source_registry_test.cc
  LIBS invoc::dsl)

# `invoc model BAD.yaml` reports FILE:LINE:COL on stderr and exits 2 (docs/cli.md, "Contracts").
if(TARGET invoc)
  foreach(bad missing-inertia zero-axis moment-arm-row unknown-key nonpositive-mass)
    add_test(NAME dsl.cli_model_bad_${bad}
             COMMAND sh -c "\"$<TARGET_FILE:invoc>\" model \"${INVOC_ROOT}/tests/data/models/${bad}.yaml\" 2>&1 | grep -q '${bad}.yaml:[0-9]*:[0-9]*: '; test $(\"$<TARGET_FILE:invoc>\" model \"${INVOC_ROOT}/tests/data/models/${bad}.yaml\" >/dev/null 2>&1; echo $?) -eq 2")
  endforeach()
  # A TUM Kitchen reach as an identify file's source (dsl/source_registry.h): identified, with
  # weights in result.json (issue 14: every source the schema accepts works in identify).
  add_test(NAME dsl.cli_identify_tum_kitchen
           COMMAND sh -c "out=$(mktemp -d) && \"$<TARGET_FILE:invoc>\" identify \"${INVOC_ROOT}/tests/data/sources/kitchen-reach.yaml\" --out \"$out/r\" --quiet && grep -q '\"weights\"' \"$out/r/result.json\" && grep -q '^  \"status\": \"solved\"' \"$out/r/result.json\"; s=$?; rm -rf \"$out\"; exit $s")
  add_test(NAME dsl.cli_model_fk_planar
           COMMAND sh -c "\"$<TARGET_FILE:invoc>\" model planar-2link --fk 0,0 | grep -qx 'hand 0.65000000000000002 0 0'")
endif()
