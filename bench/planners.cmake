if(THROWKIT_HAVE_THROW_PLANNER)
  throwkit_add_benchmark(bench_planners SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_planners.cpp LIBS throwkit::planners)
endif()
