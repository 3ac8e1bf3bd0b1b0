invoc_test_executable(solvers_tests
  SOURCES ipopt_solver_test.cc derivative_check_test.cc kkt_test.cc
  LIBS invoc::solvers invoc::zoo)
