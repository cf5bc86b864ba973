# tests/diff: `pbrview diff` — FLIP properties, hand-computed metrics, verdicts, files, CLI exit codes.
add_executable(diff_tests flip_test.cpp metrics_test.cpp diff_files_test.cpp)
target_link_libraries(diff_tests PRIVATE pbr_diff GTest::gtest_main)
gtest_discover_tests(diff_tests)

# Thin CLI checks: the exit status of `pbrview diff` on images written by a fixture.
add_executable(diff_write_cli_images write_cli_images.cpp)
target_link_libraries(diff_write_cli_images PRIVATE pbr_image)
set(diff_cli_dir "${CMAKE_CURRENT_BINARY_DIR}/cli_images")
add_test(NAME diff_cli_images COMMAND diff_write_cli_images "${diff_cli_dir}")
set_tests_properties(diff_cli_images PROPERTIES FIXTURES_SETUP diff_cli)

# name, expected exit status, arguments after `pbrview diff`
function(pbr_diff_cli_test name expected)
    add_test(NAME diff_cli_${name}
             COMMAND sh -c "\"$0\" diff \"$@\" >/dev/null 2>&1; s=$?; [ $s -eq ${expected} ] || { echo \"exit $s, expected ${expected}\"; exit 1; }"
                     $<TARGET_FILE:pbrview> ${ARGN})
    set_tests_properties(diff_cli_${name} PROPERTIES FIXTURES_REQUIRED diff_cli)
endfunction()
pbr_diff_cli_test(pass 0 "${diff_cli_dir}/a_copy.exr" "${diff_cli_dir}/a.exr")
pbr_diff_cli_test(warn 1 "${diff_cli_dir}/b.exr" "${diff_cli_dir}/a.exr" --metric relmae --fail 0.05 --warn 0.01)
pbr_diff_cli_test(fail 2 "${diff_cli_dir}/b.exr" "${diff_cli_dir}/a.exr" --metric relmae --fail 0.02)
pbr_diff_cli_test(size 3 "${diff_cli_dir}/small.exr" "${diff_cli_dir}/a.exr")
pbr_diff_cli_test(unreadable 4 "${diff_cli_dir}/broken.png" "${diff_cli_dir}/a.exr")
pbr_diff_cli_test(usage 2 "${diff_cli_dir}/b.exr" "${diff_cli_dir}/a.exr" --metric nonsense)
