invoc_test_executable(costs_tests
  SOURCES reaching_problem_test.cc identify_problem_test.cc
  LIBS invoc::formulation invoc::dsl invoc::solvers)

# The identifiability report (formulation/identifiability.h).
invoc_test_executable(identifiability_test
  SOURCES identifiability_test.cc
  LIBS invoc::formulation invoc::dsl invoc::solvers)

# Synthetic weight recovery on the human arm (KKT), with and without noise.
invoc_test_executable(identify_human_test
  SOURCES identify_human_test.cc
  LIBS invoc::formulation invoc::dsl invoc::solvers)

# Smoothing of recordings and joint identification from several recordings (issue 6).
invoc_test_executable(joint_identify_test
  SOURCES recording_smoothing_test.cc joint_identify_test.cc
  LIBS invoc::formulation invoc::dsl invoc::solvers)

# The zoo: every registered cost term × every shipped model × every scheme, derivatives against
# central differences and a converging forward solve (parametrised from the registries).
invoc_test_executable(reaching_zoo_test
  SOURCES reaching_zoo_test.cc
  LIBS invoc::formulation invoc::dsl invoc::solvers)

# Reach postures (formulation/reaching_ik.h).
invoc_test_executable(reaching_ik_test
  SOURCES reaching_ik_test.cc
  LIBS invoc::formulation invoc::dsl)

# The full motion of a solution (issue 18): torques against Lagrange's equations, derivatives
# against the collocation, point velocities against the kinematics.
invoc_test_executable(motion_test
  SOURCES motion_test.cc
  LIBS invoc::formulation invoc::dsl invoc::solvers)

# Limits in the lower level: the MPCC of the KKT reformulation, the motion's limit check
# (issue 15).
invoc_test_executable(limits_identify_test
  SOURCES limits_identify_test.cc
  LIBS invoc::formulation invoc::dsl invoc::solvers)

# Free final time (issue 20): against a golden-section search over fixed durations, derivatives.
invoc_test_executable(free_duration_test
  SOURCES free_duration_test.cc
  LIBS invoc::formulation invoc::dsl invoc::solvers)

# Free end postures (issue 20): identify.free_ends recovers weights from offset postures.
invoc_test_executable(free_ends_test
  SOURCES free_ends_test.cc
  LIBS invoc::formulation invoc::dsl invoc::solvers)

# The motion on a uniform time grid (formulation/motion_resample.h, `--resample`).
invoc_test_executable(motion_resample_test
  SOURCES motion_resample_test.cc
  LIBS invoc::formulation invoc::dsl)
