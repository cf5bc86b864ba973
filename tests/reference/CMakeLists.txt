# tests/reference: the rasterizer against the path tracer on the canonical scene, for every preset
# under studio, outdoor and furnace (README.md). References are committed (refs/*.exr) and
# regenerated on purpose with `cmake --build BUILD --target reference_regenerate`.
add_library(pbr_reference_set STATIC reference_set.cpp reference_table.cpp)
target_link_libraries(pbr_reference_set PUBLIC pbr_raster pbr_diff pbr_image)
target_compile_options(pbr_reference_set PRIVATE ${PBR_SHARED_WARNINGS})

add_executable(pbr_reference reference_main.cpp)
target_link_libraries(pbr_reference PRIVATE pbr_reference_set pbr_trace CLI11::CLI11)
target_compile_options(pbr_reference PRIVATE ${PBR_SHARED_WARNINGS})

add_executable(reference_tests reference_test.cpp)
target_link_libraries(reference_tests PRIVATE pbr_reference_set pbr_trace GTest::gtest_main)
target_compile_definitions(reference_tests PRIVATE
    PBR_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    PBR_REFERENCE_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(reference_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS reference)

# The one command that regenerates the committed references (never run by ctest; about half an
# hour on 2 cores): every preset x studio/outdoor/furnace at kReferenceSpp, plus refs/noise.json.
add_custom_target(reference_regenerate
    COMMAND pbr_reference regenerate --refs "${CMAKE_CURRENT_SOURCE_DIR}/refs"
    DEPENDS pbr_reference
    COMMENT "Path-tracing the raster-vs-reference set into ${CMAKE_CURRENT_SOURCE_DIR}/refs"
    USES_TERMINAL)
# Prints the table (the README's) without running the tests.
add_custom_target(reference_table
    COMMAND pbr_reference table --refs "${CMAKE_CURRENT_SOURCE_DIR}/refs"
            --budgets "${CMAKE_CURRENT_SOURCE_DIR}/budgets.json"
            --markdown "${CMAKE_CURRENT_BINARY_DIR}/table.md"
    DEPENDS pbr_reference
    USES_TERMINAL)
# The refined frame's table (raster::kRefinePasses passes; the README's second table).
add_custom_target(reference_table_refined
    COMMAND pbr_reference table --refs "${CMAKE_CURRENT_SOURCE_DIR}/refs" --refine 64
            --budgets "${CMAKE_CURRENT_SOURCE_DIR}/budgets_refined.json"
            --markdown "${CMAKE_CURRENT_BINARY_DIR}/table_refined.md"
    DEPENDS pbr_reference
    USES_TERMINAL)

# `pbrview compare --refine` on a tiny scene: the refined raster is written and compared.
add_test(NAME compare_cli_refine
         COMMAND sh -c "rm -rf \"$1\" && \"$0\" compare --material copper --size 32x32 --spp 8 --threads 2 --refine --out-dir \"$1\" --json >/dev/null && test -s \"$1/raster.exr\""
                 $<TARGET_FILE:pbrview> "${CMAKE_CURRENT_BINARY_DIR}/compare_cli/refine")
set_tests_properties(compare_cli_refine PROPERTIES LABELS reference TIMEOUT 120)

# `pbrview compare` end to end on a tiny scene: writes its three files, exit 0 without --fail and
# 2 with --fail 0 (the raster never matches a noisy 8-spp trace exactly).
set(compare_dir "${CMAKE_CURRENT_BINARY_DIR}/compare_cli")
add_test(NAME compare_cli_writes_files
         COMMAND sh -c "rm -rf \"$1\" && \"$0\" compare --size 32x32 --spp 8 --threads 2 --out-dir \"$1\" --json >/dev/null && test -s \"$1/raster.exr\" && test -s \"$1/trace.exr\" && test -s \"$1/compare.png\""
                 $<TARGET_FILE:pbrview> "${compare_dir}/ok")
add_test(NAME compare_cli_fail_threshold
         COMMAND sh -c "\"$0\" compare --size 32x32 --spp 8 --threads 2 --out-dir \"$1\" --fail 0 >/dev/null 2>&1; s=$?; [ $s -eq 2 ] || { echo \"exit $s, expected 2\"; exit 1; }"
                 $<TARGET_FILE:pbrview> "${compare_dir}/fail")
set_tests_properties(compare_cli_writes_files compare_cli_fail_threshold PROPERTIES LABELS reference TIMEOUT 120)
