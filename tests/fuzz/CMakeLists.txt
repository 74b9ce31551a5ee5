# libFuzzer target of the scenario loader (opt-in: -DNWT_FUZZ=ON with clang; run it
# with tests/fuzz/run_fuzz.sh). Our code is built with -fsanitize=fuzzer-no-link and
# ASan/UBSan by the top-level CMakeLists.txt; the system yaml-cpp is not instrumented.
add_executable(fuzz_scenario fuzz_scenario.cpp)
target_link_libraries(fuzz_scenario PRIVATE nwt::scenario)
target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)
