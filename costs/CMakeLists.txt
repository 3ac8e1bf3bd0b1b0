# invoc::costs — one cost term per file, the registry. Depends on invoc::models and invoc::core; knows no solver and no YAML.
add_library(invoc_costs
  arm_symbols.cc
  cost_registry.cc
  hand_jerk.cc
  planar_hand_jerk.cc
  joint_jerk.cc
  torque_change.cc
  joint_acceleration.cc
  effort.cc
  muscle_force.cc
  muscle_force_change.cc
  geodesic.cc
  absolute_work.cc
  elbow_jerk.cc
  duration.cc
)
add_library(invoc::costs ALIAS invoc_costs)
target_include_directories(invoc_costs PUBLIC ${INVOC_ROOT})
target_link_libraries(invoc_costs PUBLIC invoc::models invoc::core)
