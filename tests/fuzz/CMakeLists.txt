# Fuzzing (docs/reliability.md). Each harness defines LLVMFuzzerTestOneInput. The replay driver
# runs it on its committed corpus in every ctest run, with any compiler; with -DTILLSIM_FUZZ=ON
# (clang) each harness is also a libFuzzer executable, tillsim_fuzz_NAME.
set(TILLSIM_FUZZ_HARNESSES scenario override sweep part sieve movement calibrate table1 boundary dict plot report)
set(TILLSIM_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

# Seconds one input may take in the replay before it counts as a hang (the seeds take well under
# one even in the sanitizer build); the whole corpus of a harness gets its ctest TIMEOUT.
set(TILLSIM_FUZZ_INPUT_TIMEOUT_S 20)

foreach(h IN LISTS TILLSIM_FUZZ_HARNESSES)
  add_executable(fuzz_replay_${h} ${h}_fuzz.cpp replay_main.cpp)
  target_link_libraries(fuzz_replay_${h} PRIVATE tillsim::tillsim)
  # In scenarios/sweeps a sweep seed's relative `scenario:` resolves as it does beside its file.
  add_test(NAME fuzz_replay_${h}
           COMMAND fuzz_replay_${h} ${TILLSIM_FUZZ_INPUT_TIMEOUT_S} ${TILLSIM_FUZZ_CORPUS}/${h}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/sweeps)
  # The leaks of third-party code that LeakSanitizer is told to pass over (the sanitizer build).
  set_tests_properties(fuzz_replay_${h} PROPERTIES LABELS fuzz TIMEOUT 300
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
  if(TILLSIM_FUZZ)
    add_executable(tillsim_fuzz_${h} ${h}_fuzz.cpp)
    target_link_libraries(tillsim_fuzz_${h} PRIVATE tillsim::tillsim)
    target_link_options(tillsim_fuzz_${h} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()

# The dictionary must name every key of the schema, so it cannot go stale when keys are added.
tillsim_test(fuzz_dictionary_test dictionary_test.cpp)
target_compile_definitions(fuzz_dictionary_test PRIVATE TILLSIM_FUZZ_DICT="${CMAKE_CURRENT_SOURCE_DIR}/scenario.dict")
