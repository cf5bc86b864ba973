# The path tracer's tests: physics (furnace, mirror, glass), estimator agreement, determinism,
# and the `pbrview trace` command line. Each uses small images and a few seconds at most.
add_executable(trace_tests
    trace_test_util.cpp
    furnace_test.cpp
    estimator_test.cpp
    mirror_test.cpp
    determinism_test.cpp
    environment_map_test.cpp)
target_link_libraries(trace_tests PRIVATE pbr_trace GTest::gtest GTest::gtest_main)
gtest_discover_tests(trace_tests DISCOVERY_TIMEOUT 60)
