find_package(orocos_kdl REQUIRED)
throwkit_add_test(test_robots
  SOURCES test_loader.cpp test_kinematics_kdl.cpp test_jacobian_fd.cpp test_hubo_model.cpp test_dynamics.cpp
    test_floating_dynamics.cpp test_balance.cpp test_leg_ik.cpp
  LIBS throwkit::robots ${urdfdom_LIBRARIES} ${orocos_kdl_LIBRARIES})
target_include_directories(test_robots SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})
throwkit_add_test(test_robots_external
  SOURCES test_external_models.cpp
  LIBS throwkit::robots ${urdfdom_LIBRARIES} ${orocos_kdl_LIBRARIES}
  LABELS external)
target_include_directories(test_robots_external SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})
