# The catalogue of hostile inputs (docs/robustness.md): every file through the `invoc` commands
# that read it, exit status 2 and a located message within bounded CPU time and memory.
invoc_test_executable(hostile_cli_test
  SOURCES hostile_cli_test.cc
  LIBS)
target_compile_definitions(hostile_cli_test PRIVATE INVOC_EXE="$<TARGET_FILE:invoc>")
add_dependencies(hostile_cli_test invoc)
