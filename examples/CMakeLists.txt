# The C++ examples: programs of a few lines against the library (the in-process API that
# front ends such as a Python module wrap).
add_executable(identify_weights identify_weights.cc)
target_link_libraries(identify_weights PRIVATE invoc::pipeline)
target_compile_definitions(identify_weights
                           PRIVATE INVOC_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# The example's weights are those of `invoc identify` on the same file (result.json), to 1e-9.
if(INVOC_BUILD_TESTS AND TARGET invoc)
  add_test(NAME examples.identify_weights_matches_cli
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/identify_weights_check.sh
                   $<TARGET_FILE:identify_weights> $<TARGET_FILE:invoc>
                   ${CMAKE_CURRENT_SOURCE_DIR}/identify-planar.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/identify_weights_check)
  set_tests_properties(examples.identify_weights_matches_cli PROPERTIES TIMEOUT 120)
endif()
