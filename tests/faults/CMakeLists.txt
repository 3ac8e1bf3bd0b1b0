# Faults end to end, real processes (docs/robustness.md, "Faults"): two writers on one output
# folder, a sweep started over finished runs, a journal of another problem or damaged, killed
# workers and parents, Ctrl-C during a sweep and a solve, a full disk (RLIMIT_FSIZE), outputs
# over inputs, planted symlinks. Runs the built `invoc` through tests/app/cli_runner.h.
invoc_test_executable(faults_cli_test
  SOURCES faults_cli_test.cc
  LIBS invoc_cli_runner nlohmann_json::nlohmann_json)
