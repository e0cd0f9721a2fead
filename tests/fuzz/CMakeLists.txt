# The scene loader under libFuzzer (built with -DSVOGI_FUZZ=ON and clang; scripts/test.sh does it).
add_executable(svogi_fuzz_loader LoaderFuzzer.cpp)
target_link_libraries(svogi_fuzz_loader PRIVATE svogi_scene)
target_compile_options(svogi_fuzz_loader PRIVATE ${SVOGI_WARNINGS} ${SVOGI_SAN_FLAGS})
target_link_options(svogi_fuzz_loader PRIVATE -fsanitize=fuzzer,address,undefined)

add_executable(svogi_fuzz_corpus MakeCorpus.cpp)
target_link_libraries(svogi_fuzz_corpus PRIVATE svogi_thirdparty)
target_link_options(svogi_fuzz_corpus PRIVATE -fsanitize=address,undefined)

set(SVOGI_FUZZ_RUNS 150000 CACHE STRING "inputs the fuzz test tries (deterministic with -seed=1)")
set(corpus ${CMAKE_BINARY_DIR}/fuzz-corpus)
set(fuzz_env "ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1" "UBSAN_OPTIONS=print_stacktrace=1")

# The seed corpus: every analytic room as self-contained glTF and GLB, and seeds/ (a skinned strip as the
# tests write it, tests/cpu/SceneImportTest.cpp, buffers as a data URI).
add_test(NAME fuzz_corpus COMMAND svogi_fuzz_corpus ${CMAKE_SOURCE_DIR}/assets/scenes ${corpus}/seeds)
file(MAKE_DIRECTORY ${corpus}/grown)
set_tests_properties(fuzz_corpus PROPERTIES FIXTURES_SETUP fuzz_seeds)

# Every input that ever broke the loader, and the seeds, each run once.
add_test(NAME fuzz_regressions COMMAND svogi_fuzz_loader -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/regressions
         ${corpus}/seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
set_tests_properties(fuzz_regressions PROPERTIES FIXTURES_REQUIRED fuzz_seeds ENVIRONMENT "${fuzz_env}")

# A bounded, reproducible fuzzing run (fixed seed and count); new inputs go to the build tree's corpus.
add_test(NAME fuzz_loader COMMAND ${CMAKE_COMMAND} -E env ${fuzz_env}
         $<TARGET_FILE:svogi_fuzz_loader> -seed=1 -runs=${SVOGI_FUZZ_RUNS} -max_len=65536 -timeout=10
         -rss_limit_mb=2048 -print_final_stats=1 -dict=${CMAKE_CURRENT_SOURCE_DIR}/gltf.dict
         -artifact_prefix=${CMAKE_BINARY_DIR}/fuzz-finding- ${corpus}/grown ${corpus}/seeds
         ${CMAKE_CURRENT_SOURCE_DIR}/seeds ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
set_tests_properties(fuzz_loader PROPERTIES FIXTURES_REQUIRED fuzz_seeds TIMEOUT 600)
