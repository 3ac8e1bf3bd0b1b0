find_package(GTest REQUIRED)
include(GoogleTest)

# Test names carry their layer (issue 14): `ctest -R '^core\.'` selects a layer's tests. The
# prefix is the test's folder (tests/core -> core.), except the folders that run the `invoc`
# command on hostile inputs and faults, which test the app (tests/hostile, tests/faults ->
# app.); tests/docs (the tree and its documentation) and tests/fuzz (replays) keep their names.
# The non-gtest tests (add_test) are named the same way in each folder's CMakeLists.txt.
function(invoc_test_layer out)
  get_filename_component(folder "${CMAKE_CURRENT_SOURCE_DIR}" NAME)
  if(folder STREQUAL "hostile" OR folder STREQUAL "faults")
    set(folder app)
  endif()
  set(${out} ${folder} PARENT_SCOPE)
endfunction()

# One test executable per source folder; tests mirror the source paths (tests/core/expr_test.cc).
function(invoc_test_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE INVOC_SOURCE_DIR="${INVOC_ROOT}"
                                             INVOC_MODEL_DIR="${INVOC_MODEL_DIR}")
  invoc_test_layer(layer)
  gtest_discover_tests(${name} TEST_PREFIX "${layer}." DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(core)
add_subdirectory(solvers)
add_subdirectory(models)
add_subdirectory(costs)
add_subdirectory(dsl)
add_subdirectory(app)
add_subdirectory(faults)
add_subdirectory(formulation)
add_subdirectory(pipeline)
add_subdirectory(problems)
add_subdirectory(report)
add_subdirectory(fuzz)
add_subdirectory(hostile)
add_subdirectory(docs)
# The Python module (python/, docs/python.md): its pytest suite and examples/python/.
add_subdirectory(python)
