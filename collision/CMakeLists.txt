# throwkit::collision -- FCL self-collision / ground / world checks, allowed-collision matrix generator.
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)

add_library(collision
  src/checker.cpp
  src/geometry.cpp
  src/acm.cpp)
add_library(throwkit::collision ALIAS collision)
set_target_properties(collision PROPERTIES OUTPUT_NAME throwkit_collision EXPORT_NAME collision)
target_include_directories(collision PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
if(TARGET assimp::assimp)
  set(THROWKIT_ASSIMP assimp::assimp)
else()
  set(THROWKIT_ASSIMP ${ASSIMP_LIBRARIES})
endif()
# FCL stays PUBLIC: CollisionModel::Impl (reachable through impl()) holds FCL types, and users may pass FCL
# geometry later; assimp is an implementation detail.
target_link_libraries(collision
  PUBLIC throwkit::robots fcl
  PRIVATE ${THROWKIT_ASSIMP} $<BUILD_INTERFACE:throwkit_warnings>)
install(TARGETS collision EXPORT throwkit-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES throwkit-collision-deps.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/throwkit)
