# The cost terms (costs/*.cc) against closed forms on the planar arm, and the registry.
invoc_test_executable(cost_terms_test
  SOURCES cost_terms_test.cc
  LIBS invoc::costs invoc::dsl)
