# Google Benchmark binaries, peers in the same binary (<Case>/throwkit vs <Case>/<peer>).
function(throwkit_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark throwkit_warnings throwkit_paths)
endfunction()

foreach(part kinematics walking collision srm planners)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake" AND NOT part IN_LIST THROWKIT_EXCLUDE)
    include("${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake")
  endif()
endforeach()
