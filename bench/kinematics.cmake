find_package(orocos_kdl REQUIRED)
throwkit_add_benchmark(bench_kinematics SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_kinematics.cpp
  LIBS throwkit::robots ${urdfdom_LIBRARIES} ${orocos_kdl_LIBRARIES})
target_include_directories(bench_kinematics SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS}
  ${PROJECT_SOURCE_DIR}/tests/robots)
