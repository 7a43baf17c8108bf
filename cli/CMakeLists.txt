set(THROWKIT_CLI_SOURCES main.cpp common.cpp robot_commands.cpp)
set(THROWKIT_CLI_DEFS "")
foreach(pair "walking;walk_command.cpp;THROWKIT_HAVE_WALKING"
             "collision;collision_commands.cpp;THROWKIT_HAVE_COLLISION"
             "srm;srm_commands.cpp;THROWKIT_HAVE_SRM"
             "planners;throw_commands.cpp;THROWKIT_HAVE_PLANNERS")
  list(GET pair 0 lib)
  list(GET pair 1 src)
  list(GET pair 2 def)
  if(TARGET ${lib} AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${src}" AND (NOT lib STREQUAL "planners" OR THROWKIT_HAVE_THROW_PLANNER))
    list(APPEND THROWKIT_CLI_SOURCES ${src})
    list(APPEND THROWKIT_CLI_DEFS ${def})
    list(APPEND THROWKIT_CLI_LIBS throwkit::${lib})
  endif()
endforeach()
# The input-file parsers (--joints-file, collision case file, walking plan) as a library of their own, so the
# fuzz targets (tests/fuzz/) call the code the commands run.
add_library(throwkit_cli_inputs STATIC input_files.cpp)
target_include_directories(throwkit_cli_inputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(throwkit_cli_inputs PUBLIC $<$<TARGET_EXISTS:walking>:THROWKIT_HAVE_WALKING>)
target_link_libraries(throwkit_cli_inputs PUBLIC throwkit::robots nlohmann_json::nlohmann_json
  $<$<TARGET_EXISTS:walking>:throwkit::walking> PRIVATE throwkit_warnings)

# Files every throw command writes (plan.json, trajectories, samples, figures), shared by `throw plan` and
# `throw keyframe`.
if("THROWKIT_HAVE_PLANNERS" IN_LIST THROWKIT_CLI_DEFS)
  list(APPEND THROWKIT_CLI_SOURCES throw_export.cpp keyframe_command.cpp max_speed_command.cpp)
endif()
add_executable(throwkit_cli ${THROWKIT_CLI_SOURCES})
set_target_properties(throwkit_cli PROPERTIES OUTPUT_NAME throwkit RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(throwkit_cli PRIVATE ${THROWKIT_CLI_DEFS})
# On the one file that uses it: a per-checkout string on every file would defeat ccache across clones.
set_source_files_properties(throw_export.cpp PROPERTIES COMPILE_DEFINITIONS "THROWKIT_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
if(THROWKIT_HAVE_THROW_PLANNER)
  find_package(ompl REQUIRED)
  target_include_directories(throwkit_cli SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(throwkit_cli PRIVATE ${OMPL_LIBRARIES})
endif()
target_link_libraries(throwkit_cli PRIVATE throwkit::robots throwkit_cli_inputs ${THROWKIT_CLI_LIBS} CLI11::CLI11 nlohmann_json::nlohmann_json
  throwkit_warnings)
install(TARGETS throwkit_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
