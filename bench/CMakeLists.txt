# Benchmarks are programs that print figures (Google Benchmark), never timed tests. See README.md.
add_executable(core_benchmark core_benchmark.cc)
target_link_libraries(core_benchmark PRIVATE invoc::core benchmark::benchmark)

# B3 (docs/benchmarks.md): DTW ns per cell and the 200 × 150 pairwise matrix on 1 and 2 threads.
add_executable(dtw_benchmark dtw_benchmark.cc)
target_link_libraries(dtw_benchmark PRIVATE invoc::problems benchmark::benchmark)

# B1-inverse (N = 25, 50, 100) and B2-inverse (N = 40) of docs/benchmarks.md: set-up, KKT
# Hessian per call, whole identification, a sweep run with the set-up shared.
add_executable(kkt_benchmark kkt_benchmark.cc)
target_link_libraries(kkt_benchmark PRIVATE invoc::formulation invoc::dsl invoc::solvers
                      benchmark::benchmark)

# B1-forward (N = 25…200) and B2-minjerk / B2-forward (docs/benchmarks.md): a program printing the
# anchor table's columns (not Google Benchmark: each row is a whole process step).
add_executable(forward_benchmark forward_benchmark.cc)
target_link_libraries(forward_benchmark PRIVATE invoc::formulation invoc::dsl invoc::solvers)
target_compile_definitions(forward_benchmark PRIVATE INVOC_SOURCE_DIR="${INVOC_ROOT}")

# The weights' linearised confidence region against the identification it follows (issue 16):
# a program printing both times and the share.
add_executable(weight_uncertainty_benchmark weight_uncertainty_benchmark.cc)
target_link_libraries(weight_uncertainty_benchmark PRIVATE invoc::pipeline)
target_compile_definitions(weight_uncertainty_benchmark PRIVATE INVOC_SOURCE_DIR="${INVOC_ROOT}")

# Limits in the lower level: the MPCC's homotopy against the unconstrained KKT NLP (issue 15).
add_executable(limits_benchmark limits_benchmark.cc)
target_link_libraries(limits_benchmark PRIVATE invoc::formulation invoc::dsl invoc::solvers)

# The transfer's whole time before (the duration search) and after (one solve, free T) issue 20.
add_executable(transfer_benchmark transfer_benchmark.cc)
target_link_libraries(transfer_benchmark PRIVATE invoc::pipeline)
target_compile_definitions(transfer_benchmark PRIVATE INVOC_SOURCE_DIR="${INVOC_ROOT}")

# The schemes' convergence to the Flash–Hogan closed form, N = 10…160, planar and human arm
# (issue 16; docs/method.md, "Which scheme").
add_executable(scheme_convergence_benchmark scheme_convergence_benchmark.cc)
target_link_libraries(scheme_convergence_benchmark PRIVATE invoc::formulation invoc::dsl
                      invoc::solvers)

# The MA27-compatible LDLᵀ plug-in (solvers/hsl_ldl) against MUMPS on B1-inverse (issue 22):
# iterations, Ipopt's timing split, the weights. Run with LD_LIBRARY_PATH=<build>/solvers/hsl_ldl.
add_executable(hsl_ldl_benchmark hsl_ldl_benchmark.cc)
target_link_libraries(hsl_ldl_benchmark PRIVATE invoc::formulation invoc::dsl invoc::solvers)
add_dependencies(hsl_ldl_benchmark invoc_hsl_ldl)
