invoc_test_executable(problems_tests
  SOURCES dtw_test.cc loaders_test.cc clustering_test.cc
  LIBS invoc::problems)

# invoc dtw end to end (DESIGN.md contract): the distance alone on stdout; exit 2 with
# FILE:LINE for a malformed file. a.csv and b.csv are the points (0,0,0), (3,4,0), (6,8,0) and
# (0,0,0), (6,8,0): γ(3, 2) = 5 by hand (the middle point costs 5 against either end of b).
set(INVOC_DTW_DATA ${INVOC_ROOT}/tests/data/dtw)
add_test(NAME cli.dtw COMMAND invoc dtw ${INVOC_DTW_DATA}/a.csv ${INVOC_DTW_DATA}/b.csv)
set_tests_properties(cli.dtw PROPERTIES PASS_REGULAR_EXPRESSION "^5\n$")
add_test(NAME cli.dtw_window
         COMMAND invoc dtw ${INVOC_DTW_DATA}/a.csv ${INVOC_DTW_DATA}/b.csv --window 0)
set_tests_properties(cli.dtw_window PROPERTIES PASS_REGULAR_EXPRESSION "^5\n$")
add_test(NAME cli.dtw_bad_fields
         COMMAND invoc dtw ${INVOC_DTW_DATA}/a.csv ${INVOC_DTW_DATA}/bad_fields.csv)
set_tests_properties(cli.dtw_bad_fields PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_fields.csv:3: expected 3 fields")
add_test(NAME cli.dtw_bad_nan
         COMMAND invoc dtw ${INVOC_DTW_DATA}/bad_nan.csv ${INVOC_DTW_DATA}/a.csv)
set_tests_properties(cli.dtw_bad_nan PROPERTIES WILL_FAIL TRUE)
invoc_test_executable(robot_source_tests
  SOURCES robot_source_test.cc
  LIBS invoc::problems invoc::dsl)
