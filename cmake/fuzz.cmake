# scanforge_add_fuzzer(NAME SOURCE LIBS... SEEDS files...)
#
# A fuzz target's LLVMFuzzerTestOneInput built two ways:
# - with -DSCANFORGE_FUZZ=ON (clang): a libFuzzer binary, run by `make fuzz` for a bounded time;
# - otherwise: linked with tests/fuzz/replay_main.cc and registered as a ctest that feeds it the
#   seed files and a fixed set of mutations of them (truncations, bit flips, overwrites), so every
#   test run exercises the reader on damaged input.
option(SCANFORGE_FUZZ "Build libFuzzer targets (needs clang)" OFF)
if(SCANFORGE_FUZZ)
  # Coverage and sanitizers in every library, so the fuzzer sees inside the readers.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

function(scanforge_add_fuzzer name source)
  cmake_parse_arguments(FUZZ "" "" "LIBS;SEEDS" ${ARGN})
  if(SCANFORGE_FUZZ)
    add_executable(${name} ${source})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${name} PRIVATE ${FUZZ_LIBS})
    # The seeds start the corpus tests/fuzz/run_fuzzers.sh grows.
    file(COPY ${FUZZ_SEEDS} DESTINATION ${CMAKE_BINARY_DIR}/fuzz-corpus/${name})
  else()
    add_executable(${name} ${source} ${CMAKE_SOURCE_DIR}/tests/fuzz/replay_main.cc)
    target_link_libraries(${name} PRIVATE ${FUZZ_LIBS})
    add_test(NAME fuzz_replay.${name} COMMAND ${name} ${FUZZ_SEEDS})
    set_tests_properties(fuzz_replay.${name} PROPERTIES TIMEOUT 300)
  endif()
endfunction()
