# The path tracer's tests: physics (furnace, mirror, glass), estimator agreement, determinism,
# and the `pbrview trace` command line. Each uses small images and a few seconds at most.
add_executable(trace_tests
    trace_test_util.cpp
    furnace_test.cpp
    estimator_test.cpp
    mirror_test.cpp
    determinism_test.cpp
    environment_map_test.cpp
    path_sampler_test.cpp
    packet_test.cpp
    equirect_mapping_test.cpp)
target_link_libraries(trace_tests PRIVATE pbr_trace GTest::gtest GTest::gtest_main)
gtest_discover_tests(trace_tests DISCOVERY_TIMEOUT 60)

# The `pbrview trace` command line: outputs, the thread-count determinism through the CLI, the
# time limit, and bad input (exit 2, nothing written). 16x16 images keep each under a second.
if(TARGET pbrview)
    set(trace_cli_dir "${CMAKE_CURRENT_BINARY_DIR}/cli_files")
    file(MAKE_DIRECTORY "${trace_cli_dir}")
    set(trace_small "--size 16x16 --spp 4 --no-progress")
    add_test(NAME trace_cli_writes_exr_and_png
             COMMAND sh -c "rm -f \"$1.exr\" \"$1.png\" && \"$0\" trace ${trace_small} --out \"$1.exr\" && \"$0\" trace ${trace_small} --tonemap aces --out \"$1.png\" && test -s \"$1.exr\" && test -s \"$1.png\""
                     $<TARGET_FILE:pbrview> "${trace_cli_dir}/small")
    add_test(NAME trace_cli_one_and_two_threads_write_identical_files
             COMMAND sh -c "\"$0\" trace ${trace_small} --seed 3 --threads 1 --out \"$1_1.exr\" && \"$0\" trace ${trace_small} --seed 3 --threads 2 --out \"$1_2.exr\" && cmp \"$1_1.exr\" \"$1_2.exr\""
                     $<TARGET_FILE:pbrview> "${trace_cli_dir}/threads")
    # 10^6 spp would take minutes; the limit must stop it within a few seconds.
    add_test(NAME trace_cli_time_limit_stops_early
             COMMAND sh -c "\"$0\" trace --size 16x16 --spp 1000000 --time-limit 0.5 --no-progress --out \"$1.exr\" && test -s \"$1.exr\""
                     $<TARGET_FILE:pbrview> "${trace_cli_dir}/limited")
    set_tests_properties(trace_cli_time_limit_stops_early PROPERTIES TIMEOUT 20)
    add_test(NAME trace_cli_progress_bar_on_stderr
             COMMAND sh -c "\"$0\" trace --size 16x16 --spp 8 --progress --out \"$1.exr\" 2>&1 >/dev/null | grep -q '8/8 spp.*elapsed.*ETA'"
                     $<TARGET_FILE:pbrview> "${trace_cli_dir}/progress")
    # Bad input: exit 2 and no file.
    add_test(NAME trace_cli_rejects_bad_extension
             COMMAND sh -c "rm -f \"$1\"; \"$0\" trace ${trace_small} --out \"$1\" 2>&1 | grep -q 'must end in .png or .exr'; s=$?; \"$0\" trace ${trace_small} --out \"$1\"; [ $? -eq 2 ] && [ $s -eq 0 ] && ! [ -e \"$1\" ]"
                     $<TARGET_FILE:pbrview> "${trace_cli_dir}/bad_extension.jpg")
    set(trace_cases
        "zero_spp|--size 8x8 --spp 0" "zero_depth|--size 8x8 --spp 1 --max-depth 0"
        "missing_env|--size 8x8 --spp 1 --env no_such_environment"
        "missing_model|--size 8x8 --spp 1 --model no_such.glb" "bad_size|--size 0x5 --spp 1"
        "negative_time|--size 8x8 --spp 1 --time-limit -1"
        "bad_material|--size 8x8 --spp 1 --set roughness=3")
    foreach(case IN LISTS trace_cases)
        string(REPLACE "|" ";" case "${case}")
        list(GET case 0 name)
        list(GET case 1 args)
        add_test(NAME trace_cli_rejects_${name}
                 COMMAND sh -c "rm -f \"$1\"; \"$0\" trace --no-progress ${args} --out \"$1\"; s=$?; [ $s -eq 2 ] && ! [ -e \"$1\" ]"
                         $<TARGET_FILE:pbrview> "${trace_cli_dir}/${name}.exr")
    endforeach()
endif()
