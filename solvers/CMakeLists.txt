# invoc::solvers — the Ipopt adapter (and, later, the forward OCP, bilevel methods, sweeps).
# The only folder that includes Ipopt headers; its public headers do not.
add_library(invoc_solvers
  ipopt_solver.cc
  bilevel_kkt.cc
  bilevel_nested.cc
  transfer.cc
)
add_library(invoc::solvers ALIAS invoc_solvers)
target_include_directories(invoc_solvers PUBLIC ${INVOC_ROOT})
find_library(INVOC_UMFPACK_LIB umfpack REQUIRED)
find_path(INVOC_SUITESPARSE_INCLUDE suitesparse/umfpack.h REQUIRED)
target_include_directories(invoc_solvers PRIVATE ${INVOC_SUITESPARSE_INCLUDE})
target_link_libraries(invoc_solvers PUBLIC invoc::core
                      PRIVATE PkgConfig::IPOPT PkgConfig::NLOPT ${INVOC_UMFPACK_LIB})

# invoc::zoo — test problems with known answers (Hock–Schittkowski), shared by tests, bench/ and
# `invoc check --zoo`. Depends on core only.
add_library(invoc_zoo
  zoo/hs_problems.cc
)
add_library(invoc::zoo ALIAS invoc_zoo)
target_include_directories(invoc_zoo PUBLIC ${INVOC_ROOT})
target_link_libraries(invoc_zoo PUBLIC invoc::core)
