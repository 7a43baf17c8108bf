if(TARGET throwkit::srm)
  throwkit_add_benchmark(bench_srm SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_srm.cpp LIBS throwkit::srm)
endif()
