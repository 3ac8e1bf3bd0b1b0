invoc_test_executable(costs_tests
  SOURCES reaching_problem_test.cc identify_problem_test.cc
  LIBS invoc::costs invoc::dsl invoc::solvers)
