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

# The MA27-compatible LDLᵀ plug-in (solvers/hsl_ldl): its entry points against dense
# eigen-decompositions, and Ipopt's ma27 through it against MUMPS. Ipopt's loader finds
# libhsl.so on LD_LIBRARY_PATH, as a user's run would: invoc_test_executable's steps, with that
# environment.
add_executable(hsl_ldl_test hsl_ldl_test.cc)
target_link_libraries(hsl_ldl_test PRIVATE invoc::solvers invoc::zoo ${CMAKE_DL_LIBS}
                      GTest::gtest GTest::gtest_main)
target_compile_definitions(hsl_ldl_test PRIVATE
                           INVOC_HSL_LDL_PLUGIN="$<TARGET_FILE:invoc_hsl_ldl>")
add_dependencies(hsl_ldl_test invoc_hsl_ldl)
gtest_discover_tests(hsl_ldl_test TEST_PREFIX "solvers." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600
                     ENVIRONMENT "LD_LIBRARY_PATH=$<TARGET_FILE_DIR:invoc_hsl_ldl>")
