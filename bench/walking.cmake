# Walking benchmarks (included by bench/CMakeLists.txt when present).
if(TARGET walking)
  throwkit_add_benchmark(bench_walking SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_walking.cpp LIBS throwkit::walking)
endif()
