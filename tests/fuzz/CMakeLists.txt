# Fuzz targets, one per parser (docs: README "Fuzzing").
#  - THROWKIT_FUZZ=ON (clang): libFuzzer binaries fuzz_<target> with ASan+UBSan, and ctest cases fuzz_<target>
#    (label fuzz) that fuzz each for THROWKIT_FUZZ_SECONDS from tests/fuzz/corpus/<target>/.
#  - otherwise: fuzz_replay_<target> runs every seed once (ctest fuzz_replay_<target>), so the corpora (and any
#    crash input added to them) stay regression tests in the ordinary and sanitizer builds.
set(THROWKIT_FUZZ_SECONDS 30 CACHE STRING "Seconds each ctest fuzz_<target> case fuzzes for")
set(fuzz_targets "")
if(TARGET srm)
  list(APPEND fuzz_targets "srm|throwkit::srm")
endif()
list(APPEND fuzz_targets "urdf|throwkit::robots")
if(TARGET throwkit_cli_inputs)
  list(APPEND fuzz_targets "joints|throwkit_cli_inputs" "collision_cases|throwkit_cli_inputs")
  if(TARGET walking)
    list(APPEND fuzz_targets "walk_plan|throwkit_cli_inputs+throwkit::walking")
  endif()
endif()

set(corpus_root ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
foreach(entry ${fuzz_targets})
  string(REGEX REPLACE "[|+]" ";" parts "${entry}")
  list(GET parts 0 t)
  list(REMOVE_AT parts 0)
  if(THROWKIT_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${t})
    file(MAKE_DIRECTORY ${work} ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
    set(dict "")
    if(t STREQUAL "urdf")
      set(dict -dict=${CMAKE_CURRENT_SOURCE_DIR}/dict/urdf.dict)
    elseif(NOT t STREQUAL "srm")
      set(dict -dict=${CMAKE_CURRENT_SOURCE_DIR}/dict/json.dict)
    endif()
    # New inputs go to the build tree's corpus (first folder); the seeds are read only.
    add_test(NAME fuzz_${t}
      COMMAND fuzz_${t} -max_total_time=${THROWKIT_FUZZ_SECONDS} -timeout=20 -rss_limit_mb=2048 -print_final_stats=1
              ${dict} -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${t}- ${work} ${corpus_root}/${t})
    math(EXPR limit "${THROWKIT_FUZZ_SECONDS} + 180")
    set_tests_properties(fuzz_${t} PROPERTIES LABELS fuzz TIMEOUT ${limit})
  else()
    add_executable(fuzz_replay_${t} fuzz_${t}.cpp replay_main.cpp)
    add_test(NAME fuzz_replay_${t} COMMAND fuzz_replay_${t} ${corpus_root}/${t})
    set_tests_properties(fuzz_replay_${t} PROPERTIES TIMEOUT 300)
    set(exe fuzz_replay_${t})
  endif()
  if(THROWKIT_FUZZ)
    set(exe fuzz_${t})
  endif()
  target_link_libraries(${exe} PRIVATE ${parts} throwkit_warnings)
endforeach()

# The malformed corpora through the CLI (ordinary and sanitizer builds).
if(NOT THROWKIT_FUZZ AND TARGET throwkit_cli AND COMMAND throwkit_add_test)
  throwkit_add_test(test_malformed_cli SOURCES test_malformed_cli.cpp PROPERTIES TIMEOUT 120)
  add_dependencies(test_malformed_cli throwkit_cli)
endif()
