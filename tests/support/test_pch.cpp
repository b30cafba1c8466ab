// Owner of the test executables' shared precompiled header (tests/CMakeLists.txt:
// replan_test_pch); compiles to nothing.
