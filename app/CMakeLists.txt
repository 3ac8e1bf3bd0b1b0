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
  identify_run.cc
  progress_printer.cc
  joint_identify_run.cc
  solve_limits.cc
  cmd_model.cc
)

add_executable(invoc ${INVOC_APP_SOURCES})
target_include_directories(invoc PRIVATE ${INVOC_ROOT} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(invoc PRIVATE invoc::core invoc::solvers invoc::zoo invoc::pipeline invoc::report CLI11::CLI11)
if(TARGET invoc::dsl)
  target_link_libraries(invoc PRIVATE invoc::dsl)
endif()
if(TARGET invoc::models)
  target_link_libraries(invoc PRIVATE invoc::models)
endif()
# Command-line smoke tests: tests/app/CMakeLists.txt.

# Result files (result.json, trajectory.csv, atomic writes) and the SVG line-plot builder, shared
# by solve and the later identify/transfer/cluster commands.
target_sources(invoc PRIVATE output_folder.cc)
target_link_libraries(invoc PRIVATE nlohmann_json::nlohmann_json)

# CLI11 and nlohmann-json are header-only and heavy: compile them once for all subcommand files
# (keeps a fresh build within reach of a 2-core machine).
target_precompile_headers(invoc PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp>)

# Problem sources, DTW and clustering: invoc dtw, cluster, synth.
target_link_libraries(invoc PRIVATE invoc::problems)

# `cmake --install build --prefix P`: P/bin/invoc and the shipped models in P/share/invoc/models,
# where the installed binary looks for them first (dsl/model_catalog.h ModelSearchPath), so the
# installation works wherever P is and without the source tree. Component `tool`.
include(GNUInstallDirs)
install(TARGETS invoc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tool)
install(DIRECTORY ${INVOC_ROOT}/models/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/invoc/models
        COMPONENT tool FILES_MATCHING PATTERN "*.yaml" PATTERN "*.urdf")
