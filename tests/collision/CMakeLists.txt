# Collision checker: closed forms, fast path == plain FCL on random poses, padding, ground, meshes.
throwkit_add_test(test_collision
  SOURCES test_checker.cpp test_acm.cpp
  LIBS throwkit::collision Threads::Threads
  LABELS threaded)

# The shipped Hubo KHR-4: 10,000 random poses, fast path == plain FCL (verdict, pairs, minimum distance).
throwkit_add_test(test_collision_hubo SOURCES test_hubo.cpp LIBS throwkit::collision)

# The UR5 with STL meshes from ../shared/models (label external: skipped when the folder is absent).
throwkit_add_test(test_collision_ur5 SOURCES test_ur5.cpp LIBS throwkit::collision LABELS external)

throwkit_add_test(test_cli_collision SOURCES test_cli_collision.cpp LIBS throwkit::robots nlohmann_json::nlohmann_json)
add_dependencies(test_cli_collision throwkit_cli)

# The regression suite of named Hubo poses (docs/interfaces.md, collision case file).
if(TARGET throwkit_cli AND EXISTS ${PROJECT_SOURCE_DIR}/tests/data/collision_cases.json)
  add_test(NAME collision_regress
    COMMAND $<TARGET_FILE:throwkit_cli> collision regress ${PROJECT_SOURCE_DIR}/tests/data/collision_cases.json)
endif()

# Independent check of the case file from the URDF numbers alone (no FCL): slow (about 2 minutes), label long.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/tests/data/collision_cases.json)
  add_test(NAME collision_cases_independent
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/shell_distance.py ${PROJECT_SOURCE_DIR}/tests/data/collision_cases.json)
  set_tests_properties(collision_cases_independent PROPERTIES LABELS long)
endif()
