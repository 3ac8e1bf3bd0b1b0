# The Python module `invoc` (docs/python.md): a package python/invoc/ (__init__.py, the
# dict-to-YAML bridge, type stubs) around the pybind11 extension `invoc._invoc`, which wraps
# pipeline/ (the use cases), report/ (their files), dsl/ (the loaders) and models/ (kinematics and
# dynamics). Built into ${CMAKE_CURRENT_BINARY_DIR}/invoc so that
#   PYTHONPATH=build/python /usr/bin/python3 -c "import invoc"
# works in the build tree; `cmake --install build --component python` copies the package to
# INVOC_PYTHON_INSTALL_DIR.
#
# The invoc libraries are static and built without -fPIC (Debian's gcc makes them PIE, whose
# code reaches other libraries' data through copy relocations and its thread-locals as
# local-exec TLS: neither is possible in a shared object). So the module links PIC copies of
# them, invoc_<layer>_pic, built from the same sources with the same flags, definitions and
# per-source options; invoc::<layer> dependencies become the copies'. About as much compile
# work as the libraries themselves; -DINVOC_PYTHON=OFF skips it.
set(invoc_pic_layers core models costs formulation problems solvers dsl pipeline report)
# The imported targets of the layers' folders are theirs alone (not GLOBAL): found again here.
if(NOT TARGET PkgConfig::URDFDOM)
  pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
endif()
# Every dependency must be a target here (or a plain library): else the module is left out,
# with the reason, rather than the configuration failing.
foreach(layer ${invoc_pic_layers})
  get_target_property(deps invoc_${layer} LINK_LIBRARIES)
  foreach(dep ${deps})
    if(dep MATCHES "::" AND NOT dep MATCHES "^invoc::" AND NOT TARGET ${dep})
      message(WARNING "python/: ${dep} (of invoc_${layer}) is not known here: the Python module "
                      "is not built; find it in python/CMakeLists.txt")
      return()
    endif()
  endforeach()
endforeach()
foreach(layer ${invoc_pic_layers})
  set(lib invoc_${layer})
  get_target_property(dir ${lib} SOURCE_DIR)
  get_target_property(srcs ${lib} SOURCES)
  set(abs_srcs "")
  foreach(src ${srcs})
    if(NOT IS_ABSOLUTE "${src}")
      set(src "${dir}/${src}")
    endif()
    list(APPEND abs_srcs "${src}")
    foreach(prop COMPILE_OPTIONS COMPILE_DEFINITIONS)
      get_source_file_property(value "${src}" DIRECTORY "${dir}" ${prop})
      if(value)
        set_source_files_properties("${src}" PROPERTIES ${prop} "${value}")
      endif()
    endforeach()
  endforeach()
  add_library(${lib}_pic STATIC ${abs_srcs})
  set_target_properties(${lib}_pic PROPERTIES POSITION_INDEPENDENT_CODE ON)
  foreach(prop INCLUDE_DIRECTORIES COMPILE_DEFINITIONS COMPILE_OPTIONS INTERFACE_INCLUDE_DIRECTORIES
               INTERFACE_COMPILE_DEFINITIONS INTERFACE_COMPILE_OPTIONS)
    get_target_property(value ${lib} ${prop})
    if(value)
      set_property(TARGET ${lib}_pic PROPERTY ${prop} "${value}")
    endif()
  endforeach()
  get_target_property(deps ${lib} LINK_LIBRARIES)
  set(pic_deps "")
  foreach(dep ${deps})
    string(REGEX REPLACE "^invoc::(.*)$" "invoc_\\1_pic" dep "${dep}")
    list(APPEND pic_deps "${dep}")
  endforeach()
  target_link_libraries(${lib}_pic PUBLIC ${pic_deps})
  get_target_property(deps_of ${lib} MANUALLY_ADDED_DEPENDENCIES)
  if(deps_of)
    add_dependencies(${lib}_pic ${deps_of})
  endif()
endforeach()

# One translation unit per area, so that a change recompiles one of them (pybind11 is heavy).
pybind11_add_module(_invoc MODULE
  module.cc        # PYBIND11_MODULE: the areas below, in order
  problems.cc      # InputError, Problem (files and dicts), Recording, the loaders
  progress.cc      # the Observer that calls a Python callable, the GIL, Ctrl-C
  results.cc       # result objects: numpy arrays, attributes, write(folder)
  use_cases.cc     # solve, identify, sweep, transfer, cluster, sparsity, synthesize, pipeline
  models.cc        # Model: forward kinematics, inverse dynamics, mass matrix
)
target_link_libraries(_invoc PRIVATE invoc_report_pic invoc_pipeline_pic invoc_dsl_pic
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
