invoc_test_executable(dsl_model_tests
  SOURCES model_loader_test.cc
  LIBS invoc::dsl)
