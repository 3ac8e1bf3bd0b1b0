find_package(orocos_kdl REQUIRED)
invoc_test_executable(models_tests
  SOURCES dynamics_test.cc kinematics_test.cc urdf_import_test.cc inverse_kinematics_test.cc
  LIBS invoc::models invoc::dsl ${orocos_kdl_LIBRARIES})
target_include_directories(models_tests PRIVATE ${orocos_kdl_INCLUDE_DIRS})
