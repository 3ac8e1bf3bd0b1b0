# The Python module's tests (python.*): the pytest suite and the two examples of
# examples/python/, run by Debian's python3 (the one the module is built for) with the build's
# package on PYTHONPATH. The suite compares the module with the `invoc` binary of this build.
if(TARGET _invoc AND TARGET invoc)
  set(invoc_python_env
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
      "PYTHONDONTWRITEBYTECODE=1"
      "INVOC_SOURCE_DIR=${INVOC_ROOT}"
      "INVOC_CLI=$<TARGET_FILE:invoc>"
      "MPLBACKEND=Agg")
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME python.example_identify_numpy
           COMMAND ${Python3_EXECUTABLE} ${INVOC_ROOT}/examples/python/identify_numpy.py
                   ${CMAKE_CURRENT_BINARY_DIR}/example_identify_numpy)
  add_test(NAME python.example_sweep_weights
           COMMAND ${Python3_EXECUTABLE} ${INVOC_ROOT}/examples/python/sweep_weights.py
                   ${CMAKE_CURRENT_BINARY_DIR}/example_sweep_weights)
  set_tests_properties(python.pytest python.example_identify_numpy python.example_sweep_weights
                       PROPERTIES ENVIRONMENT "${invoc_python_env}" TIMEOUT 600)
endif()
