# invoc::models — kinematic chains, symbolic kinematics and rigid-body dynamics, muscles, URDF
# import. Depends on invoc::core only (and urdfdom for the importer). Model files in data/ are
# parsed by dsl/ (only dsl/ reads YAML).
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)

add_library(invoc_models
  arm_model.cc
  frames.cc
  kinematics.cc
  dynamics.cc
  arm_functions.cc
  urdf_import.cc
  xml_prescan.cc
  inverse_kinematics.cc
)
add_library(invoc::models ALIAS invoc_models)
target_include_directories(invoc_models PUBLIC ${INVOC_ROOT})
target_link_libraries(invoc_models PUBLIC invoc::core Eigen3::Eigen PRIVATE PkgConfig::URDFDOM)
