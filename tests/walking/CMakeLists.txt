# Walking module tests (GoogleTest): closed forms, known answers and invariants -- no stored outputs.
throwkit_add_test(test_walking
  SOURCES test_lipm.cpp test_foot_placement.cpp test_circle.cpp test_fourier.cpp test_walk.cpp
  LIBS throwkit::walking
  LABELS walking)

# The `walk` command, run as a process (only when the CLI is part of the build).
if(TARGET throwkit_cli)
  throwkit_add_test(test_walk_cli SOURCES test_walk_cli.cpp LIBS nlohmann_json::nlohmann_json LABELS walking cli)
  add_dependencies(test_walk_cli throwkit_cli)
endif()
