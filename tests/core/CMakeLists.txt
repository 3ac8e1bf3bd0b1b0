invoc_test_executable(core_tests
  SOURCES expr_test.cc derivative_test.cc sparsity_test.cc function_test.cc transcription_test.cc
          fast_paths_test.cc atomic_file_test.cc pattern_cells_test.cc
  LIBS invoc::core)
