if(THROWKIT_HAVE_THROW_PLANNER)
  throwkit_add_benchmark(bench_planners SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_planners.cpp LIBS throwkit::planners)
  target_compile_definitions(bench_planners PRIVATE THROWKIT_BINARY_DIR="${PROJECT_BINARY_DIR}")
endif()
