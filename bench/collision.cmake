# Self-collision speed on the Hubo KHR-4: the throwkit fast path vs plain FCL on every enabled pair, same binary.
throwkit_add_benchmark(bench_collision SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_collision.cpp
  LIBS throwkit::collision throwkit::robots)
