set(THROWKIT_PLANNERS_SOURCES src/ballistics.cpp src/profile.cpp)
# The throw planner needs the collision and SRM libraries (and OMPL); the ball flight and profiles do not.
if(TARGET collision AND TARGET srm AND TARGET ik)
  find_package(ompl REQUIRED)
  list(APPEND THROWKIT_PLANNERS_SOURCES src/setup.cpp src/throw_planner.cpp src/keyframe.cpp src/stance.cpp
    src/whole_body.cpp src/stance_throw.cpp src/max_speed.cpp)
  set(THROWKIT_HAVE_THROW_PLANNER ON PARENT_SCOPE)
  set(THROWKIT_HAVE_THROW_PLANNER ON)
endif()
add_library(planners ${THROWKIT_PLANNERS_SOURCES})
add_library(throwkit::planners ALIAS planners)
set_target_properties(planners PROPERTIES OUTPUT_NAME throwkit_planners EXPORT_NAME planners)
target_include_directories(planners PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(planners PUBLIC throwkit::robots PRIVATE $<BUILD_INTERFACE:throwkit_warnings>)
if(THROWKIT_HAVE_THROW_PLANNER)
  target_include_directories(planners SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(planners PUBLIC throwkit::collision throwkit::srm throwkit::ik throwkit::walking PRIVATE ${OMPL_LIBRARIES})
endif()
install(TARGETS planners EXPORT throwkit-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
