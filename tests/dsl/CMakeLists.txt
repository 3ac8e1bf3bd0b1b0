invoc_test_executable(dsl_model_tests
  SOURCES model_loader_test.cc
  LIBS invoc::dsl)

# Problem files (dsl/problem_loader.h) and docs/dsl.md against the registries.
invoc_test_executable(dsl_problem_tests
  SOURCES problem_loader_test.cc docs_test.cc
  LIBS invoc::dsl)
