# The use cases as library calls (pipeline/): the identification-method registry, and a method
# registered by the test itself run through identify (test_method.h, shared with the sweep half).
invoc_test_executable(method_registry_test
  SOURCES method_registry_test.cc
  LIBS invoc::pipeline)

# The sweep use case in-process: the test's own method (test_method.h) through the sweep's
# forked workers from several starts, against the single identify; the caller's journal protocol.
invoc_test_executable(pipeline_sweep_test
  SOURCES sweep_test.cc
  LIBS invoc::pipeline)

# Solve, cluster and sparsity in-process: result structs and observer events (use_cases_test.cc);
# the plans before a solve, --vary's cases and a sweep's starts and identity (plans_test.cc).
invoc_test_executable(pipeline_use_cases_test
  SOURCES use_cases_test.cc plans_test.cc
  LIBS invoc::pipeline)

# The linearised confidence region of the weights (weight_uncertainty.h): coverage of the hidden
# weights over seeded 1 mm noise on the planar arm, and its warning.
invoc_test_executable(pipeline_weight_uncertainty_test
  SOURCES weight_uncertainty_test.cc
  LIBS invoc::pipeline)

# The parametric bootstrap against the linearised region (weight_bootstrap.h).
invoc_test_executable(pipeline_weight_bootstrap_test
  SOURCES weight_bootstrap_test.cc
  LIBS invoc::pipeline)

# Limits in the lower level as a user meets them (examples/limits/): every method recovers the
# weights of a recording at its elbow velocity limit; without the limit, kkt's answer is wrong and
# the result says so (issue 15).
invoc_test_executable(pipeline_limits_test
  SOURCES limits_use_case_test.cc
  LIBS invoc::pipeline)

# Which solver setting (pipeline/sparsity.h, issue 22): the log–log growth fit on synthetic data,
# and three MUMPS orderings measured in real solves of B1-inverse at N = 20; the recommended block
# reproduces the weights in an independent identification.
invoc_test_executable(pipeline_sparsity_settings_test
  SOURCES sparsity_settings_test.cc
  LIBS invoc::pipeline)

# identify.trim (issue 20): a planar reach padded with 0.3 s of rest and 1 mm noise identifies
# the weights of the motion alone within its 95 % interval (path distance); located errors for
# malformed trim blocks and a recording that never moves.
invoc_test_executable(pipeline_trim_identify_test
  SOURCES trim_identify_test.cc
  LIBS invoc::pipeline)

# The transfer in one solve (issue 20): the kitchen motions at their velocity limits with a free
# duration, no longer than the duration search made them; a fixed duration too short names the
# limit.
invoc_test_executable(pipeline_transfer_limits_test
  SOURCES transfer_limits_test.cc
  LIBS invoc::pipeline)

# The region of a joint identification (weight_uncertainty.h, issue 16): three planar reaches of
# one motion type; the information of the recordings adds and the joint region lies inside each
# recording's own.
invoc_test_executable(pipeline_joint_weight_uncertainty_test
  SOURCES joint_weight_uncertainty_test.cc
  LIBS invoc::pipeline)

# An infeasible fixed-duration solve names the shortest duration the limits allow, found by a
# minimum-time solve; the same problem solves 1 % above it and is infeasible 3 % below (issue 21).
invoc_test_executable(pipeline_shortest_duration_test
  SOURCES shortest_duration_test.cc
  LIBS invoc::pipeline)

# The MAP estimate (identify.prior, issue 16): negligible and strong priors, the KKT MAP weights
# against a line search of the same objective, the Laplace posterior against its curvature, and
# the file's located errors.
invoc_test_executable(pipeline_map_prior_test
  SOURCES map_prior_test.cc
  LIBS invoc::pipeline)
