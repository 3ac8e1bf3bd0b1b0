# The shared runner of the CLI tests (cli_runner.{h,cc}): it runs the built `invoc` (INVOC_EXE).
add_library(invoc_cli_runner STATIC cli_runner.cc)
target_link_libraries(invoc_cli_runner PUBLIC GTest::gtest)
target_include_directories(invoc_cli_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(invoc_cli_runner PUBLIC INVOC_EXE="$<TARGET_FILE:invoc>"
                                                   INVOC_SOURCE_DIR="${INVOC_ROOT}")
add_dependencies(invoc_cli_runner invoc)

# A test executable that runs `invoc` through the shared runner.
function(invoc_cli_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  invoc_test_executable(${name} SOURCES ${name}.cc
                        LIBS invoc_cli_runner nlohmann_json::nlohmann_json ${ARG_LIBS})
endfunction()

# Smoke tests of the command line: exit statuses are part of the interface (docs/cli.md).
add_test(NAME app.cli.version COMMAND invoc --version)
add_test(NAME app.cli.help COMMAND invoc --help)
add_test(NAME app.cli.check_zoo COMMAND invoc check --zoo --solve)
add_test(NAME app.cli.unknown_option COMMAND invoc check --no-such-option)
set_tests_properties(app.cli.unknown_option PROPERTIES WILL_FAIL TRUE)

# invoc solve / validate / list end to end (tests/app/solve_cli_test.cc).
invoc_cli_test(solve_cli_test)

# invoc identify end to end (tests/app/identify_cli_test.cc).
invoc_cli_test(identify_cli_test)
if(INVOC_HAVE_MPI AND MPIEXEC_EXECUTABLE)  # the bootstrap on MPI ranks, as sweep_cli_test's
  target_compile_definitions(identify_cli_test PRIVATE INVOC_TEST_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()

# invoc sweep (threads, resume, MPI) and invoc sparsity end to end (tests/app/sweep_cli_test.cc).
invoc_cli_test(sweep_cli_test)
if(INVOC_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  # mpirun --allow-run-as-root --oversubscribe -np 2 (CI runs as root on 2 cores).
  target_compile_definitions(sweep_cli_test PRIVATE INVOC_TEST_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()

# invoc transfer end to end (tests/app/transfer_cli_test.cc).
invoc_cli_test(transfer_cli_test LIBS invoc::dsl invoc::problems)

# invoc check FILE: the derivative checker on a problem file and its KKT reformulation (the
# checker's own correctness is tested in tests/solvers/derivative_check_test.cc).
add_test(NAME app.cli_check_problem_file_and_kkt
         COMMAND invoc check ${INVOC_ROOT}/examples/planar-reach.yaml --kkt)
add_test(NAME app.cli_check_human_arm
         COMMAND invoc check ${INVOC_ROOT}/examples/reach-mixed.yaml)
add_test(NAME app.cli_check_bad_file_exits_2
         COMMAND bash -c "\"$0\" check \"$1\"; test $? -eq 2" $<TARGET_FILE:invoc>
                 ${INVOC_ROOT}/tests/data/problems/does-not-exist.yaml)

# invoc pipeline end to end on data/synthetic-kitchen (tests/app/pipeline_cli_test.cc).
invoc_cli_test(pipeline_cli_test LIBS invoc::formulation invoc::dsl invoc::problems invoc::solvers)

# The one-command kitchen example: pipeline (identify per cluster) then transfer to the iCub with
# the identified weights (examples/kitchen-transfer/run.sh).
add_test(NAME app.example_kitchen_identify_and_transfer
         COMMAND sh ${INVOC_ROOT}/examples/kitchen-transfer/run.sh $<TARGET_FILE:invoc>
                 ${CMAKE_CURRENT_BINARY_DIR}/kitchen-transfer)
set_tests_properties(app.example_kitchen_identify_and_transfer PROPERTIES TIMEOUT 300)

# Solver failures and atomic results end to end (issue 9): limits, infeasible and NaN problems,
# unwritable outputs, nested evaluation limits (failure_cli_test.cc); SIGKILL at random moments
# during `invoc solve` (atomic_write_cli_test.cc). Both use the shared runner cli_runner.{h,cc}.
invoc_cli_test(failure_cli_test)

invoc_cli_test(atomic_write_cli_test)

# The CLI's outputs on every example, solver failures and the hostile catalogue against their
# capture from the binary before the re-cut of issue 14 (tests/data/golden/, captured by
# scripts/capture-golden.sh; tolerances in golden_cli_test.cc).
invoc_cli_test(golden_cli_test)

# A newcomer's mistakes and the words that come back (issue 21): did-you-mean for a command,
# "no such file", an unavailable linear solver, the worst violation of an infeasible problem,
# check --kkt on identify files, dtw without a reach bound, and the plausibility warnings of
# dsl/plausibility.h in validate, solve and identify.
invoc_cli_test(newcomer_cli_test LIBS invoc::solvers)

# An install that moves (tests/app/install_test.sh): cmake --install into a temporary prefix,
# then the installed invoc solves an example in another folder, with its models found beside it.
add_test(NAME app.install_moves
         COMMAND sh ${INVOC_ROOT}/tests/app/install_test.sh ${CMAKE_BINARY_DIR} ${INVOC_ROOT})
set_tests_properties(app.install_moves PROPERTIES TIMEOUT 120)

# A command refuses a folder holding another command's result.json (issue 18).
invoc_cli_test(output_folder_cli_test)
