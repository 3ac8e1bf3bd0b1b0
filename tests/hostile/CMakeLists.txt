# The catalogue of hostile inputs (docs/robustness.md): every file through the `invoc` commands
# that read it, exit status 2 and a located message within bounded CPU time and memory
# (tests/app/cli_runner.h, InvocBounded: 10 s CPU, 2 GiB address space).
invoc_test_executable(hostile_cli_test
  SOURCES hostile_cli_test.cc
  LIBS invoc_cli_runner)

# Path-valued and planted inputs: Ipopt options naming files, ./ipopt.opt, a model file planted
# under a shipped name, FIFOs and devices where a file is expected.
invoc_test_executable(security_hostile_test
  SOURCES security_hostile_test.cc
  LIBS invoc_cli_runner)

# URDFs shaped to break a graph walk or a recursive parser (deep, cyclic, wide, long).
invoc_test_executable(graph_hostile_test
  SOURCES graph_hostile_test.cc
  LIBS invoc_cli_runner)
target_include_directories(graph_hostile_test PRIVATE ${INVOC_ROOT})  # tests/models/urdf_samples.h

# Bad inputs that once ended in a library message, an unlocated one, a place in the shipped
# model instead of the user's file, or a refusal by the solving command of what validate had
# accepted; and that property over mutated example files.
invoc_test_executable(message_hostile_test
  SOURCES message_hostile_test.cc
  LIBS invoc_cli_runner)

# Sizes computed from user numbers: ranges and the work budget (core/work_budget.h).
invoc_test_executable(size_hostile_test SOURCES size_hostile_test.cc LIBS invoc_cli_runner)
