# The study behind `replan-cli bench` (core API + the real binary + PNG reading).
add_executable(bench_study_test bench_study_test.cpp $<TARGET_OBJECTS:replan_test_main>)
target_include_directories(bench_study_test PRIVATE support)
target_link_libraries(bench_study_test PRIVATE replan_core replan_headless Catch2::Catch2)
replan_use_test_pch(bench_study_test)
target_compile_definitions(bench_study_test PRIVATE REPLAN_CLI="$<TARGET_FILE:replan-cli>")
add_dependencies(bench_study_test replan-cli)
catch_discover_tests(bench_study_test EXTRA_ARGS --warn NoTests PROPERTIES TIMEOUT 600)
