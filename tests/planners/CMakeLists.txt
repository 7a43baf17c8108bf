throwkit_add_test(test_planners SOURCES test_ballistics.cpp test_profile.cpp LIBS throwkit::planners)
if(THROWKIT_HAVE_THROW_PLANNER)
  throwkit_add_test(test_stance SOURCES test_stance.cpp LIBS throwkit::planners)
  # The throw tests share one right_arm_waist map in build/test-srm-cache, built once by this fixture.
  add_test(NAME srm_test_map_for_throws
    COMMAND ${PROJECT_BINARY_DIR}/throwkit srm build --group right_arm_waist --ee ball --samples 1000000
            --cache-dir ${PROJECT_BINARY_DIR}/test-srm-cache)
  set_tests_properties(srm_test_map_for_throws PROPERTIES FIXTURES_SETUP srm_test_map TIMEOUT 600)
  throwkit_add_test(test_throw SOURCES test_throw.cpp LIBS throwkit::planners
    PROPERTIES FIXTURES_REQUIRED srm_test_map)
  throwkit_add_test(test_whole_body SOURCES test_whole_body.cpp LIBS throwkit::planners
    PROPERTIES FIXTURES_REQUIRED srm_test_map)
  throwkit_add_test(test_stance_map SOURCES test_stance_map.cpp LIBS throwkit::planners LABELS threaded
    PROPERTIES FIXTURES_REQUIRED srm_test_map)
  throwkit_add_test(test_throw_cli SOURCES test_throw_cli.cpp LIBS nlohmann_json::nlohmann_json
    PROPERTIES FIXTURES_REQUIRED srm_test_map)
  add_dependencies(test_throw_cli throwkit_cli)
endif()
if(THROWKIT_HAVE_THROW_PLANNER)
  throwkit_add_test(test_throw_long SOURCES test_throw_long.cpp LIBS throwkit::planners LABELS long
    PROPERTIES FIXTURES_REQUIRED srm_test_map TIMEOUT 3000)
endif()
if(THROWKIT_HAVE_THROW_PLANNER)
  # The key-frame throw needs no map; test_keyframe_cli's first-pitch case plans with the SRM one.
  throwkit_add_test(test_keyframe SOURCES test_keyframe.cpp LIBS throwkit::planners)
  throwkit_add_test(test_keyframe_cli SOURCES test_keyframe_cli.cpp LIBS throwkit::planners nlohmann_json::nlohmann_json
    PROPERTIES FIXTURES_REQUIRED srm_test_map)
  add_dependencies(test_keyframe_cli throwkit_cli)
endif()
if(THROWKIT_HAVE_THROW_PLANNER)
  # scripts/table1.py on 2 seeds: its numbers must equal those of the plans it ran (Debian's python3).
  add_test(NAME table1_script
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/planners/test_table1.py ${PROJECT_BINARY_DIR}/throwkit
            ${PROJECT_BINARY_DIR}/test-srm-cache ${PROJECT_BINARY_DIR}/test-table1)
  set_tests_properties(table1_script PROPERTIES FIXTURES_REQUIRED srm_test_map TIMEOUT 300)
endif()
