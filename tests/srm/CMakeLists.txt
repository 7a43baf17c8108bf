if(NOT TARGET srm)
  return()
endif()
throwkit_add_test(test_srm_map SOURCES test_srm_map.cpp LIBS throwkit::srm LABELS threaded)
throwkit_add_test(test_srm_collision SOURCES test_srm_collision.cpp LIBS throwkit::srm)
throwkit_add_test(test_cli_srm SOURCES test_cli_srm.cpp LIBS throwkit::srm nlohmann_json::nlohmann_json LABELS threaded)
add_dependencies(test_cli_srm throwkit_cli)
# Long randomized runs (ctest -L long, ./test.sh --long): a Hubo map of a million samples, thread-count and
# shard determinism at full size.
throwkit_add_test(test_srm_long SOURCES test_srm_long.cpp LIBS throwkit::srm nlohmann_json::nlohmann_json LABELS long)
add_dependencies(test_srm_long throwkit_cli)
# Crash safety of the cache: SIGKILL mid-build, concurrent builds, full disk, read-only folder (CLI processes).
throwkit_add_test(test_srm_faults SOURCES test_srm_faults.cpp LIBS throwkit::srm LABELS threaded PROPERTIES TIMEOUT 300)
add_dependencies(test_srm_faults throwkit_cli)
