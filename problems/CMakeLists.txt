# invoc::problems — problem sources (tracking data, synthetic demonstrations, clusters), their
# data formats, DTW and clustering. Knows no Ipopt and no YAML (dsl/source_loader parses the
# `source:` block into the option structs declared here).
add_library(invoc_problems
  dtw.cc
  csv_reader.cc
  trajectory_csv.cc
  motion_csv.cc
  motion_onset.cc
  tum_kitchen.cc
  clustering.cc
  tracking_source.cc
  synthetic.cc
)
add_library(invoc::problems ALIAS invoc_problems)
target_include_directories(invoc_problems PUBLIC ${INVOC_ROOT})
target_link_libraries(invoc_problems PUBLIC invoc::formulation invoc::models invoc::core
                                     PRIVATE Threads::Threads)
# The DTW inner loop is the hot path (B3 of docs/benchmarks.md): -O3 vectorises the anti-diagonal loop;
# -fno-math-errno lets sqrt become a vector instruction (sqrt of a sum of squares never sets
# errno, so nothing is lost).
set_source_files_properties(dtw.cc PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")
target_sources(invoc_problems PRIVATE robot_source.cc robot_execution.cc)  # transfer: robot source, reference sampling, execution
