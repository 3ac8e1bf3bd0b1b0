# The Python module `invoc` (docs/python.md): a package python/invoc/ (__init__.py, the
# dict-to-YAML bridge, type stubs) around the pybind11 extension `invoc._invoc`, which wraps
# pipeline/ (the use cases), report/ (their files), dsl/ (the loaders) and models/ (kinematics and
# dynamics). Built into ${CMAKE_CURRENT_BINARY_DIR}/invoc so that
#   PYTHONPATH=build/python /usr/bin/python3 -c "import invoc"
# works in the build tree; `cmake --install build --component python` copies the package to
# INVOC_PYTHON_INSTALL_DIR.
#
# The module links the layer libraries themselves: with INVOC_PYTHON the top-level CMakeLists.txt
# builds them as position-independent code (a PIE's copy relocations and local-exec TLS are not
# possible in a shared object).
# One translation unit per area, so that a change recompiles one of them (pybind11 is heavy).
pybind11_add_module(_invoc MODULE
  module.cc        # PYBIND11_MODULE: the areas below, in order
  problems.cc      # InputError, Problem (files and dicts), Recording, the loaders
  progress.cc      # the Observer that calls a Python callable, the GIL, Ctrl-C
  results.cc       # result objects: numpy arrays, attributes, write(folder)
  use_cases.cc     # solve, identify, sweep, transfer, cluster, sparsity, synthesize, pipeline
  models.cc        # Model: forward kinematics, inverse dynamics, mass matrix
)
target_link_libraries(_invoc PRIVATE invoc::report invoc::pipeline invoc::dsl
                                     nlohmann_json::nlohmann_json)
# The module exports PyInit__invoc alone (invoc.map).
target_link_options(_invoc PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/invoc.map)
set_target_properties(_invoc PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/invoc.map)
set_target_properties(_invoc PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/invoc)

set(INVOC_PYTHON_FILES __init__.py __init__.pyi _yaml.py py.typed)
foreach(f ${INVOC_PYTHON_FILES})
  configure_file(invoc/${f} ${CMAKE_CURRENT_BINARY_DIR}/invoc/${f} COPYONLY)
endforeach()

# Where `cmake --install` puts the package: the interpreter's own platlib (Debian's python3:
# /usr/local/lib/python3.X/dist-packages; a virtual environment's python: its site-packages).
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
  OUTPUT_VARIABLE invoc_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
set(INVOC_PYTHON_INSTALL_DIR "${invoc_platlib}" CACHE PATH "Where cmake --install puts the invoc package")
install(TARGETS _invoc LIBRARY DESTINATION ${INVOC_PYTHON_INSTALL_DIR}/invoc COMPONENT python)
foreach(f ${INVOC_PYTHON_FILES})
  install(FILES invoc/${f} DESTINATION ${INVOC_PYTHON_INSTALL_DIR}/invoc COMPONENT python)
endforeach()
