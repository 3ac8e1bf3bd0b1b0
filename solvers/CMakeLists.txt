# invoc::solvers — the Ipopt adapter (and, later, the forward OCP, bilevel methods, sweeps).
# The only folder that includes Ipopt headers; its public headers do not.
add_library(invoc_solvers
  ipopt_solver.cc
  bilevel_kkt.cc
)
add_library(invoc::solvers ALIAS invoc_solvers)
target_include_directories(invoc_solvers PUBLIC ${INVOC_ROOT})
target_link_libraries(invoc_solvers PUBLIC invoc::core PRIVATE PkgConfig::IPOPT)

# invoc::zoo — test problems with known answers (Hock–Schittkowski), shared by tests, bench/ and
# `invoc check --zoo`. Depends on core only.
add_library(invoc_zoo
  zoo/hs_problems.cc
)
add_library(invoc::zoo ALIAS invoc_zoo)
target_include_directories(invoc_zoo PUBLIC ${INVOC_ROOT})
target_link_libraries(invoc_zoo PUBLIC invoc::core)
