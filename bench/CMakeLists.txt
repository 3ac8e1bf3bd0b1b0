# Benchmarks are programs that print figures (Google Benchmark), never timed tests. See README.md.
add_executable(core_benchmark core_benchmark.cc)
target_link_libraries(core_benchmark PRIVATE invoc::core benchmark::benchmark)
