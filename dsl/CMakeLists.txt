# invoc::dsl — the only folder that reads YAML: model files now, problem files later.
# Errors a user can cause are dsl::InputError "FILE:LINE:COL: message" (yaml_error.h).
add_library(invoc_dsl
  yaml_error.cc
  yaml_guard.cc
  scalar_expression.cc
  model_loader.cc
)
add_library(invoc::dsl ALIAS invoc_dsl)
target_include_directories(invoc_dsl PUBLIC ${INVOC_ROOT})
target_link_libraries(invoc_dsl PUBLIC invoc::models invoc::core yaml-cpp)
target_compile_definitions(invoc_dsl PRIVATE INVOC_MODEL_DIR="${INVOC_MODEL_DIR}")

# Problem files: schema table, parser and validation, spec -> costs::ReachingSpec + solver options.
target_sources(invoc_dsl PRIVATE problem_spec.cc problem_schema.cc problem_loader.cc model_catalog.cc
                                 node_expression.cc
                                 plausibility.cc)
target_link_libraries(invoc_dsl PUBLIC invoc::formulation invoc::solvers)
# Transfer files: the robot source block, URDF robots, identify result.json weights.
target_sources(invoc_dsl PRIVATE robot_source_parser.cc robot_source_loader.cc)
target_link_libraries(invoc_dsl PUBLIC invoc::problems)
# Problem-source files (cluster and synthetic-set YAML): dsl/source_loader.h.
target_sources(invoc_dsl PRIVATE source_loader.cc pipeline_loader.cc)
# A file of any kind, told by its top-level keys (invoc validate, invoc list symbols).
target_sources(invoc_dsl PRIVATE file_kind.cc)
# Problem sources by name and the one path from a problem file's source to its recording.
target_sources(invoc_dsl PRIVATE source_registry.cc)
# The ground_truth.json of invoc synth (the kitchen pipeline's comparison): dsl/ground_truth.h.
target_sources(invoc_dsl PRIVATE ground_truth.cc)
target_link_libraries(invoc_dsl PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(invoc_dsl PUBLIC invoc::problems)
