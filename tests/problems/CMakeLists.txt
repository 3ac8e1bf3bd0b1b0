invoc_test_executable(problems_tests
  SOURCES dtw_test.cc loaders_test.cc clustering_test.cc synthetic_test.cc
          source_loader_test.cc tum_origin_test.cc robot_source_test.cc work_budget_test.cc
          csv_reader_test.cc
  LIBS invoc::problems invoc::dsl nlohmann_json::nlohmann_json)

# invoc dtw end to end (docs/cli.md, "Contracts"): the distance alone on stdout; exit 2 with
# FILE:LINE for a malformed file. a.csv and b.csv are the points (0,0,0), (3,4,0), (6,8,0) and
# (0,0,0), (6,8,0): γ(3, 2) = 5 by hand (the middle point costs 5 against either end of b).
set(INVOC_DTW_DATA ${INVOC_ROOT}/tests/data/dtw)
add_test(NAME problems.cli.dtw COMMAND invoc dtw ${INVOC_DTW_DATA}/a.csv ${INVOC_DTW_DATA}/b.csv)
set_tests_properties(problems.cli.dtw PROPERTIES PASS_REGULAR_EXPRESSION "^5\n$")
add_test(NAME problems.cli.dtw_window
         COMMAND invoc dtw ${INVOC_DTW_DATA}/a.csv ${INVOC_DTW_DATA}/b.csv --window 0)
set_tests_properties(problems.cli.dtw_window PROPERTIES PASS_REGULAR_EXPRESSION "^5\n$")
add_test(NAME problems.cli.dtw_bad_fields
         COMMAND invoc dtw ${INVOC_DTW_DATA}/a.csv ${INVOC_DTW_DATA}/bad_fields.csv)
set_tests_properties(problems.cli.dtw_bad_fields PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_fields.csv:3: expected 3 fields")
add_test(NAME problems.cli.dtw_bad_nan
         COMMAND invoc dtw ${INVOC_DTW_DATA}/bad_nan.csv ${INVOC_DTW_DATA}/a.csv)
set_tests_properties(problems.cli.dtw_bad_nan PROPERTIES WILL_FAIL TRUE)

# invoc cluster on the shipped synthetic set: three clusters of four (the set has three motion
# types of four demonstrations; which is which is checked against ground_truth.json by
# problems_tests).
add_test(NAME problems.cli.cluster
         COMMAND invoc cluster ${INVOC_ROOT}/data/synthetic-kitchen/cluster.yaml
                 --out ${CMAKE_CURRENT_BINARY_DIR}/cluster_out)
set_tests_properties(problems.cli.cluster PROPERTIES
  PASS_REGULAR_EXPRESSION "12 motions, kmeans, k = 3, silhouette [0-9.]+, sizes 4 4 4")
add_test(NAME problems.cli.cluster_bad_key COMMAND invoc cluster ${INVOC_ROOT}/tests/data/dtw/bad_cluster.yaml)
set_tests_properties(problems.cli.cluster_bad_key PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_cluster.yaml:4:3: unknown key 'methd' in cluster; did you mean 'method'")
# The nuisance-by-nuisance diagnosis of weight recovery on the synthetic kitchen generator
# (docs/method.md, "Noisy recordings"): a command-line driver, not a test.
add_executable(kitchen_diagnose kitchen_diagnose.cc)
target_link_libraries(kitchen_diagnose PRIVATE invoc::problems invoc::dsl invoc::formulation
                      invoc::solvers invoc::models)
target_compile_definitions(kitchen_diagnose PRIVATE INVOC_SOURCE_DIR="${INVOC_ROOT}")

# Onset and offset from the hand speed (problems/motion_onset.h, identify.trim): the minimum-jerk
# profile's analytic crossing, the walk back to the motion's first sample, noise, malformed cases.
invoc_test_executable(problems_motion_onset_test
  SOURCES motion_onset_test.cc
  LIBS invoc::problems)
