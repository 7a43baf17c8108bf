# The SRM filters samples with the collision checker: without it there is no srm library.
if(NOT TARGET throwkit::collision)
  message(STATUS "srm: not built (the collision library is missing)")
  return()
endif()
# nlohmann_json parses and writes the SRM file header; header-only, used privately.
find_package(nlohmann_json 3 REQUIRED)
add_library(srm
  src/hash.cpp
  src/format.cpp
  src/map.cpp
  src/builder.cpp
  src/cache.cpp)
add_library(throwkit::srm ALIAS srm)
set_target_properties(srm PROPERTIES OUTPUT_NAME throwkit_srm EXPORT_NAME srm)
target_include_directories(srm PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(srm
  PUBLIC throwkit::robots throwkit::collision Threads::Threads
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:throwkit_warnings>)
install(TARGETS srm EXPORT throwkit-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
