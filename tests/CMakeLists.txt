# Test tree mirrors the library folders (OMPL-style). Each folder adds its own GoogleTest executables.
# Labels: long (./test.sh --long), external (../shared models), install, walking, threaded (runs threads: the
# TSan stage, ./test.sh --sanitize thread), fuzz (libFuzzer runs, only in a THROWKIT_FUZZ tree: ./test.sh --fuzz).
include(GoogleTest)

# throwkit_add_test(NAME SOURCES... LIBS ... [LABELS ...] [PROPERTIES prop value ...])
function(throwkit_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS;PROPERTIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main throwkit_warnings throwkit_paths)
  set(props ${T_PROPERTIES})
  if(T_LABELS)
    list(APPEND props LABELS "${T_LABELS}")
  endif()
  if(props)
    gtest_discover_tests(${name} PROPERTIES ${props} DISCOVERY_TIMEOUT 60)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

foreach(dir robots walking collision srm ik planners cli install fuzz)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt" AND NOT dir IN_LIST THROWKIT_EXCLUDE)
    add_subdirectory(${dir})
  endif()
endforeach()
