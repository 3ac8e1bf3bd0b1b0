find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per source folder; tests mirror the source paths (tests/core/expr_test.cc).
function(invoc_test_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE INVOC_SOURCE_DIR="${INVOC_ROOT}"
                                             INVOC_MODEL_DIR="${INVOC_MODEL_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(core)
add_subdirectory(solvers)
add_subdirectory(models)
add_subdirectory(dsl)
add_subdirectory(app)
add_subdirectory(faults)
add_subdirectory(formulation)
add_subdirectory(problems)
add_subdirectory(fuzz)
add_subdirectory(hostile)
add_subdirectory(docs)
