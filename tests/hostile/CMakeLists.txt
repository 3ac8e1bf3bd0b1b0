# The catalogue of hostile inputs (docs/robustness.md): every file through the `invoc` commands
# that read it, exit status 2 and a located message within bounded CPU time and memory
# (tests/app/cli_runner.h, InvocBounded: 10 s CPU, 2 GiB address space).
invoc_test_executable(hostile_cli_test
  SOURCES hostile_cli_test.cc
  LIBS invoc_cli_runner)
