# invoc::pipeline — the use cases as library calls: each takes loaded specs and an options struct,
# reports progress to an Observer (pipeline/observer.h) and returns a result struct. Never prints,
# never writes result files (report/ does), never parses command lines (app/ does).
add_library(invoc_pipeline observer.cc)
add_library(invoc::pipeline ALIAS invoc_pipeline)
target_include_directories(invoc_pipeline PUBLIC ${INVOC_ROOT})
target_link_libraries(invoc_pipeline PUBLIC invoc::dsl invoc::problems invoc::formulation
                                            invoc::solvers invoc::core)

# Identification: the method registry, single and joint identification.
target_sources(invoc_pipeline PRIVATE identify_input.cc method_registry.cc methods/kkt_method.cc
                                      weight_uncertainty.cc weight_bootstrap.cc
                                      methods/nested_method.cc identify.cc joint_identify.cc)

# Sweeps and transfer.
target_sources(invoc_pipeline PRIVATE transfer.cc sweep.cc)
# A sweep's starts and its journal identity (a JSON object: solvers::SweepOptions::identity).
target_sources(invoc_pipeline PRIVATE sweep_plan.cc)
target_link_libraries(invoc_pipeline PRIVATE nlohmann_json::nlohmann_json)
# The cases of invoc sparsity --vary; the derivative check of invoc check FILE; invoc validate.
target_sources(invoc_pipeline PRIVATE sparsity_cases.cc derivative_check.cc
                                      validate.cc identify_warnings.cc model_query.cc)

# Clustering, the kitchen pipeline, solve, sparsity, synthesize.
target_sources(invoc_pipeline PRIVATE solve.cc shortest_duration.cc cluster.cc synthesize.cc sparsity.cc
                                      kitchen_pipeline.cc)
