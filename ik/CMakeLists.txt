add_library(ik src/tracker.cpp src/capacity.cpp)
add_library(throwkit::ik ALIAS ik)
set_target_properties(ik PROPERTIES OUTPUT_NAME throwkit_ik EXPORT_NAME ik)
target_include_directories(ik PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ik PUBLIC throwkit::robots PRIVATE $<BUILD_INTERFACE:throwkit_warnings>)
install(TARGETS ik EXPORT throwkit-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
