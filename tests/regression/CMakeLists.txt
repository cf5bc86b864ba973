# tests/regression: image regression of the rasterizer against committed goldens (scenes.json,
# golden/*.png). One ctest per scene; a failure writes actual/expected/heat map and one HTML report
# under ${CMAKE_CURRENT_BINARY_DIR}/report/ and prints its path. The suite never writes goldens:
# re-baseline on purpose with `cmake --build BUILD --target regression_rebaseline` (README.md).
add_executable(pbr_regression regression_main.cpp regression_scenes.cpp regression_report.cpp)
target_link_libraries(pbr_regression PRIVATE pbr_raster pbr_diff pbr_image CLI11::CLI11)
target_compile_options(pbr_regression PRIVATE ${PBR_SHARED_WARNINGS})

set(regression_scenes "${CMAKE_CURRENT_SOURCE_DIR}/scenes.json")
set(regression_golden "${CMAKE_CURRENT_SOURCE_DIR}/golden")
set(regression_work "${CMAKE_CURRENT_BINARY_DIR}/actual")
set(regression_report "${CMAKE_CURRENT_BINARY_DIR}/report")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${regression_scenes}")

file(READ "${regression_scenes}" regression_json)
string(JSON regression_count LENGTH "${regression_json}" scenes)
math(EXPR regression_last "${regression_count} - 1")
foreach(i RANGE ${regression_last})
    string(JSON name GET "${regression_json}" scenes ${i} name)
    add_test(NAME regression_${name}
             COMMAND pbr_regression check --scenes "${regression_scenes}"
                     --golden "${regression_golden}" --work "${regression_work}"
                     --report "${regression_report}" ${name})
    set_tests_properties(regression_${name} PROPERTIES LABELS regression TIMEOUT 120)
endforeach()

# The tolerance must catch a small real change: roughness 0.35 -> 0.37 on red plastic measured
# LDR-FLIP mean 0.0197 (4x the 0.005 tolerance). Both renders are fresh, so this holds whatever
# state the goldens are in.
add_test(NAME regression_sensitivity_roughness
         COMMAND pbr_regression sensitivity --scenes "${regression_scenes}"
                 --golden "${regression_golden}" --work "${regression_work}/sensitivity"
                 --set roughness=0.37 sphere_red_plastic_studio)
set_tests_properties(regression_sensitivity_roughness PROPERTIES LABELS regression TIMEOUT 120)

# The scene list covers every preset, several models and environments, and has every golden.
add_test(NAME regression_scene_list_covers_every_preset
         COMMAND pbr_regression lint --scenes "${regression_scenes}" --golden "${regression_golden}")
set_tests_properties(regression_scene_list_covers_every_preset PROPERTIES LABELS regression)

# The one re-baseline command (never run by ctest): renders every scene and rewrites golden/.
add_custom_target(regression_rebaseline
    COMMAND pbr_regression rebaseline --scenes "${regression_scenes}" --golden "${regression_golden}"
    DEPENDS pbr_regression
    COMMENT "Re-baselining ${regression_golden} from the current rasterizer"
    USES_TERMINAL)
