# libFuzzer targets (clang only): configure a separate build with
#   CXX=clang++ cmake -B build-fuzz -DREPLAN_FUZZ=ON
# and run e.g. build-fuzz/fuzz_map tests/fuzz/corpus/map -max_total_time=30
# The sanitizer build (-DREPLAN_SANITIZE=ON with clang) has them too, as target
# replan_fuzz_targets (see the top CMakeLists.txt).
add_custom_target(replan_fuzz_targets)
foreach(target fuzz_map fuzz_scen fuzz_changes fuzz_lesson)
  add_executable(${target} ${CMAKE_CURRENT_LIST_DIR}/${target}.cpp)
  target_link_libraries(${target} PRIVATE replan_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(replan_fuzz_targets ${target})
endforeach()
