# Benchmarks are programs that print figures (Google Benchmark), never timed tests. See README.md.
add_executable(core_benchmark core_benchmark.cc)
target_link_libraries(core_benchmark PRIVATE invoc::core benchmark::benchmark)

# BENCHMARKS.md B3: DTW ns per cell and the 200 × 150 pairwise matrix on 1 and 2 threads.
add_executable(dtw_benchmark dtw_benchmark.cc)
target_link_libraries(dtw_benchmark PRIVATE invoc::problems benchmark::benchmark)
