# libhsl.so: MA27's entry points over AMD + an LDLᵀ with static pivoting (SuiteSparse's AMD and
# LDL), for Debian's Ipopt 3.11, which loads "libhsl.so" at run time when linear_solver is ma27
# (docs/linear_solvers.md). A plug-in: nothing links against it; Ipopt finds it through
# LD_LIBRARY_PATH=<build>/solvers/hsl_ldl. It depends on SuiteSparse only (no invoc library).
find_library(INVOC_LDL_LIB ldl REQUIRED)
find_library(INVOC_AMD_LIB amd REQUIRED)
add_library(invoc_hsl_ldl MODULE hsl_ldl.cc)
set_target_properties(invoc_hsl_ldl PROPERTIES OUTPUT_NAME hsl PREFIX lib)
target_include_directories(invoc_hsl_ldl PRIVATE ${INVOC_SUITESPARSE_INCLUDE})
target_link_libraries(invoc_hsl_ldl PRIVATE ${INVOC_LDL_LIB} ${INVOC_AMD_LIB}
                      ${INVOC_SUITESPARSECONFIG_LIB})
