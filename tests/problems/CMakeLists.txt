invoc_test_executable(problems_tests
  SOURCES dtw_test.cc
  LIBS invoc::problems)
