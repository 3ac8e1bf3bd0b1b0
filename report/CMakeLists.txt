# invoc::report — writers that turn results into files: result.json, trajectory CSV, atomic
# writes with a manifest, SVG figures and spy plots. Never solves; never reads YAML.
add_library(invoc_report
  result_files.cc
  output_folder.cc
  svg_plot.cc
  spy_plot.cc
  transfer_result.cc
  sweep_result.cc
)
add_library(invoc::report ALIAS invoc_report)
target_include_directories(invoc_report PUBLIC ${INVOC_ROOT})
target_link_libraries(invoc_report PUBLIC invoc::pipeline invoc::formulation invoc::solvers invoc::core
                                          nlohmann_json::nlohmann_json)

# The files of solve, cluster, synth, sparsity and the kitchen pipeline.
target_sources(invoc_report PRIVATE solve_result.cc cluster_result.cc synth_result.cc sparsity_result.cc
                                    kitchen_pipeline_result.cc)

# The files of identify and the joint identification.
target_sources(invoc_report PRIVATE identify_result.cc weight_uncertainty_result.cc)

# report.html beside every result.json (issue 18).
target_sources(invoc_report PRIVATE html_report.cc identify_html.cc)
