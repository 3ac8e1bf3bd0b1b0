# The use cases as library calls (pipeline/): the identification-method registry, and a method
# registered by the test itself run through identify (test_method.h, shared with the sweep half).
invoc_test_executable(method_registry_test
  SOURCES method_registry_test.cc
  LIBS invoc::pipeline)
