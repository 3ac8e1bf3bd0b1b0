invoc_test_executable(solvers_tests
  SOURCES ipopt_solver_test.cc derivative_check_test.cc kkt_test.cc sweep_test.cc
          solver_failure_test.cc
  LIBS invoc::solvers invoc::zoo)

# The sparsity report against Ipopt's printed counts, on the planar arm's forward and KKT NLPs.
invoc_test_executable(sparsity_report_test
  SOURCES sparsity_report_test.cc
  LIBS invoc::solvers invoc::formulation invoc::dsl)
