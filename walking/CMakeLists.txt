# throwkit::walking -- LIPM walking references (Kajita 2001 3D-LIPM, Erbatur & Kurt natural ZMP). Eigen only.
add_library(walking
  src/lipm.cpp
  src/foot_placement.cpp
  src/footstep.cpp
  src/support_polygon.cpp
  src/pattern.cpp
  src/timeline.cpp
  src/lipm_walk.cpp
  src/fourier.cpp)
add_library(throwkit::walking ALIAS walking)
set_target_properties(walking PROPERTIES OUTPUT_NAME throwkit_walking EXPORT_NAME walking)
target_compile_features(walking PUBLIC cxx_std_17)
target_include_directories(walking PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(walking PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:throwkit_warnings>)
install(TARGETS walking EXPORT throwkit-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
