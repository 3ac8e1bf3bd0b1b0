# invoc::formulation — the optimisation problems built from a model and cost terms: the forward
# reaching problem, the bilevel identification (single recording and joint), the identifiability
# analysis, the smoothing of recordings and the reach postures. Knows no solver and no YAML.
add_library(invoc_formulation
  reaching_ik.cc
  reaching_problem.cc
  motion_limits.cc
  motion_resample.cc
  identify_problem.cc
  identifiability.cc
  recording_smoothing.cc
  joint_identify_problem.cc
  cost_of_time.cc
)
add_library(invoc::formulation ALIAS invoc_formulation)
target_include_directories(invoc_formulation PUBLIC ${INVOC_ROOT})
target_link_libraries(invoc_formulation PUBLIC invoc::costs invoc::models invoc::core)
