add_library(planners
  src/ballistics.cpp
  src/profile.cpp)
add_library(throwkit::planners ALIAS planners)
set_target_properties(planners PROPERTIES OUTPUT_NAME throwkit_planners EXPORT_NAME planners)
target_include_directories(planners PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(planners PUBLIC throwkit::robots PRIVATE $<BUILD_INTERFACE:throwkit_warnings>)
install(TARGETS planners EXPORT throwkit-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
