# invoc::core — symbolic expressions, derivatives, sparsity, compiled functions, the generic NLP.
# Knows no arms, no YAML, no solvers.
add_library(invoc_core
  expr.cc
  derivative.cc
  sparsity.cc
  function.cc
  nlp.cc
  derivative_check.cc
  block_nlp.cc
  block_nlp_stack.cc
  transcription.cc
  kkt.cc
  work_budget.cc
  atomic_file.cc
  pattern_cells.cc
)
add_library(invoc::core ALIAS invoc_core)
target_include_directories(invoc_core PUBLIC ${INVOC_ROOT})
target_link_libraries(invoc_core PUBLIC Eigen3::Eigen Threads::Threads)
