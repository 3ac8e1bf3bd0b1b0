invoc_test_executable(solvers_tests
  SOURCES ipopt_solver_test.cc derivative_check_test.cc kkt_test.cc sweep_test.cc
          solver_failure_test.cc
  LIBS invoc::solvers invoc::zoo)

# The sparsity report against Ipopt's printed counts, on the planar arm's forward and KKT NLPs.
invoc_test_executable(sparsity_report_test
  SOURCES sparsity_report_test.cc
  LIBS invoc::solvers invoc::formulation invoc::dsl)

# ∂x*/∂w on the active set (solvers/lower_level_sensitivity.h) against central differences of
# Ipopt re-solves: a small weighted NLP with active bound and row, the planar reach with an
# active elbow-velocity limit.
invoc_test_executable(lower_level_sensitivity_test
  SOURCES lower_level_sensitivity_test.cc
  LIBS invoc::solvers invoc::formulation invoc::dsl)
