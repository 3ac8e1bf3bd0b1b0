# invoc::solvers — the Ipopt adapter (and, later, the forward OCP, bilevel methods, sweeps).
# The only folder that includes Ipopt headers; its public headers do not.
add_library(invoc_solvers
  ipopt_solver.cc
  solve_status.cc
  bilevel_kkt.cc
  bilevel_nested.cc
  lower_level_sensitivity.cc
  sparsity_report.cc
  sweep.cc
  transfer.cc
)
add_library(invoc::solvers ALIAS invoc_solvers)
target_include_directories(invoc_solvers PUBLIC ${INVOC_ROOT})
find_library(INVOC_UMFPACK_LIB umfpack REQUIRED)
find_path(INVOC_SUITESPARSE_INCLUDE suitesparse/umfpack.h REQUIRED)
target_include_directories(invoc_solvers PRIVATE ${INVOC_SUITESPARSE_INCLUDE})
target_link_libraries(invoc_solvers PUBLIC invoc::core
                      PRIVATE PkgConfig::IPOPT PkgConfig::NLOPT ${INVOC_UMFPACK_LIB})

# Sparsity reports: symbolic analysis of the augmented system under AMD, COLAMD, SYMAMD, METIS
# (Debian's CHOLMOD has its partition module, with METIS) — solvers/sparsity_report.cc.
find_library(INVOC_CHOLMOD_LIB cholmod REQUIRED)
find_library(INVOC_COLAMD_LIB colamd REQUIRED)
find_library(INVOC_SUITESPARSECONFIG_LIB suitesparseconfig REQUIRED)
target_link_libraries(invoc_solvers PRIVATE ${INVOC_CHOLMOD_LIB} ${INVOC_COLAMD_LIB}
                      ${INVOC_SUITESPARSECONFIG_LIB})

# Sweeps (solvers/sweep.h): threads always; MPI where it is found (INVOC_WITH_MPI).
# Ipopt's sequential MUMPS brings its own stub MPI (libmpiseq, MPI_Init, MPI_Comm_rank, … as
# no-ops); linking the real libmpi into the same process makes MUMPS call OpenMPI with its stub
# communicator ("PB allocation in DMUMPS_LOAD_INIT"). So the MPI sweep is a plugin,
# invoc_sweep_mpi (sweep_mpi.cc, the only file that includes mpi.h), which sweep.cc loads with
# dlopen(RTLD_LOCAL | RTLD_DEEPBIND) only under mpirun: the plugin binds to OpenMPI, MUMPS keeps
# its stubs. The project enables CXX only, so MPI's CXX component is what is found; the plugin
# calls the C API, which MPI::MPI_CXX provides. INVOC_HAVE_MPI tells the tests.
target_link_libraries(invoc_solvers PRIVATE nlohmann_json::nlohmann_json Threads::Threads
                      ${CMAKE_DL_LIBS})
set(INVOC_HAVE_MPI OFF)
if(INVOC_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(INVOC_HAVE_MPI ON)
    # solve_status.cc for the status words (journal validation); it needs only the headers of
    # Ipopt and NLopt (their enums), not the libraries, which must stay out of the plugin. Its
    # interrupt flag is the plugin's own: under mpirun Ctrl-C is mpirun's (docs/cli.md).
    # core/atomic_file.cc: the journal's writes (the plugin links no invoc library).
    add_library(invoc_sweep_mpi MODULE sweep_mpi.cc sweep.cc solve_status.cc
                ${INVOC_ROOT}/core/atomic_file.cc)
    target_include_directories(invoc_sweep_mpi PRIVATE ${INVOC_ROOT}
        $<TARGET_PROPERTY:PkgConfig::IPOPT,INTERFACE_INCLUDE_DIRECTORIES>
        $<TARGET_PROPERTY:PkgConfig::NLOPT,INTERFACE_INCLUDE_DIRECTORIES>)
    target_compile_definitions(invoc_sweep_mpi PRIVATE INVOC_SWEEP_MPI_PLUGIN_BUILD=1)
    target_link_libraries(invoc_sweep_mpi PRIVATE MPI::MPI_CXX nlohmann_json::nlohmann_json
                          Threads::Threads)
    target_compile_definitions(invoc_solvers PRIVATE
                               INVOC_SWEEP_MPI_PLUGIN="$<TARGET_FILE:invoc_sweep_mpi>")
    add_dependencies(invoc_solvers invoc_sweep_mpi)
    message(STATUS "MPI found: invoc sweep runs under mpirun (${MPIEXEC_EXECUTABLE})")
  else()
    message(STATUS "MPI not found: invoc sweep runs on threads only")
  endif()
endif()
set(INVOC_HAVE_MPI ${INVOC_HAVE_MPI} PARENT_SCOPE)

# invoc::zoo — test problems with known answers (Hock–Schittkowski), shared by tests, bench/ and
# `invoc check --zoo`. Depends on core only.
add_library(invoc_zoo
  zoo/hs_problems.cc
)
add_library(invoc::zoo ALIAS invoc_zoo)
target_include_directories(invoc_zoo PUBLIC ${INVOC_ROOT})
target_link_libraries(invoc_zoo PUBLIC invoc::core)

# The MA27-compatible LDLᵀ plug-in for Ipopt 3.11 (libhsl.so; docs/linear_solvers.md).
add_subdirectory(hsl_ldl)
