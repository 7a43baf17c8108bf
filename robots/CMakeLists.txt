add_library(robots
  src/model.cpp
  src/loader.cpp
  src/kinematics.cpp
  src/dynamics.cpp
  src/balance.cpp
  src/joint_parser.cpp
  src/files.cpp
  src/leg_ik.cpp)
add_library(throwkit::robots ALIAS robots)
set_target_properties(robots PROPERTIES OUTPUT_NAME throwkit_robots EXPORT_NAME robots)
target_include_directories(robots PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(robots
  PUBLIC Eigen3::Eigen
  PRIVATE ${urdfdom_LIBRARIES} tinyxml2::tinyxml2 $<BUILD_INTERFACE:throwkit_warnings>)
# Eigen's fixed-size types change alignment (and so their ABI) with the instruction set: code that links our
# libraries must be compiled with the same -march, so the flag is part of the exported interface.
if(THROWKIT_NATIVE)
  target_compile_options(robots PUBLIC -march=native)
endif()
target_include_directories(robots SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
# On the one file that uses them: per-checkout strings on every file would defeat ccache across clones.
set_source_files_properties(src/loader.cpp PROPERTIES COMPILE_DEFINITIONS
  "THROWKIT_SOURCE_DATA_DIR=\"${THROWKIT_SOURCE_DATA_DIR}\";THROWKIT_INSTALL_DATA_DIR=\"${THROWKIT_INSTALL_DATA_DIR}\"")
install(TARGETS robots EXPORT throwkit-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
