# The `invoc` executable (CLI11). One file per subcommand: app/cmd_<name>.cc; the list of
# registrations is app/commands.cc.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/version.h @ONLY)

set(INVOC_APP_SOURCES
  main.cc
  commands.cc
  cmd_solve.cc
  cmd_identify.cc
  cmd_transfer.cc
  cmd_cluster.cc
  cmd_sweep.cc
  cmd_sparsity.cc
  cmd_validate.cc
  cmd_list.cc
  cmd_check.cc
  cmd_dtw.cc
  cmd_synth.cc
  cmd_pipeline.cc
)
# `invoc model` is the models developer's app/cmd_model.cc; a placeholder stands in until it exists.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_model.cc)
  list(APPEND INVOC_APP_SOURCES cmd_model.cc)
else()
  list(APPEND INVOC_APP_SOURCES cmd_model_placeholder.cc)
endif()

add_executable(invoc ${INVOC_APP_SOURCES})
target_include_directories(invoc PRIVATE ${INVOC_ROOT} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(invoc PRIVATE invoc::core invoc::solvers invoc::zoo CLI11::CLI11)
if(TARGET invoc::dsl)
  target_link_libraries(invoc PRIVATE invoc::dsl)
endif()
if(TARGET invoc::models)
  target_link_libraries(invoc PRIVATE invoc::models)
endif()

if(INVOC_BUILD_TESTS)
  # Smoke tests of the command line: exit statuses are part of the interface (docs/cli.md).
  add_test(NAME cli.version COMMAND invoc --version)
  add_test(NAME cli.help COMMAND invoc --help)
  add_test(NAME cli.check_zoo COMMAND invoc check --zoo --solve)
  add_test(NAME cli.unknown_option COMMAND invoc check --no-such-option)
  add_test(NAME cli.not_yet_available COMMAND invoc dtw a.csv b.csv)
  set_tests_properties(cli.unknown_option PROPERTIES WILL_FAIL TRUE)
  set_tests_properties(cli.not_yet_available PROPERTIES
    PASS_REGULAR_EXPRESSION "invoc dtw: not yet available in this version")
endif()
