# tests/cli: the command-line contract of `pbrview` (subcommands, exit codes, outputs) that
# users' scripts rely on. Each test runs build/pbrview and checks its exit status, and where it
# matters a pattern in its output.

# name, expected exit status, regex the combined output must match ("" = any), args...
function(pbr_cli_test name expected pattern)
    add_test(NAME cli_${name}
             COMMAND sh -c "out=$(\"$0\" \"$@\" 2>&1); s=$?; echo \"$out\"; [ $s -eq ${expected} ] || { echo \"exit $s, expected ${expected}\"; exit 1; }"
                     $<TARGET_FILE:pbrview> ${ARGN})
    if(NOT pattern STREQUAL "")
        set_tests_properties(cli_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${pattern}")
    endif()
endfunction()

set(cli_dir "${CMAKE_CURRENT_BINARY_DIR}/files")
file(MAKE_DIRECTORY "${cli_dir}")
file(WRITE "${cli_dir}/malformed.json" "{ \"roughness\": 0.5, ")
file(WRITE "${cli_dir}/out_of_range.json" "{ \"metallic\": 1.5 }")
file(WRITE "${cli_dir}/unknown_key.json" "{ \"shininess\": 0.5 }")
file(WRITE "${cli_dir}/ok.json" "{ \"baseColor\": [0.5, 0.5, 0.5], \"roughness\": 0.3 }")

pbr_cli_test(help 0 "brdf" --help)
pbr_cli_test(unknown_subcommand 2 "" no-such-command)
# Lambertian albedo 0.5 at normal incidence: f = 0.5 / pi = 0.159154943.
pbr_cli_test(brdf_eval_lambert 0 "f = 0\\.15915" brdf eval --set model=lambert
             --set baseColor=0.5,0.5,0.5 --wi 0,0,1 --wo 0.6,0,0.8)
pbr_cli_test(brdf_eval_json_file 0 "f = " brdf eval --material "${cli_dir}/ok.json" --wi 0,0,1
             --wo 0,0.6,0.8)
pbr_cli_test(brdf_eval_zero_direction 2 "cannot be normalised" brdf eval --wi 0,0,0 --wo 0,0,1)
pbr_cli_test(brdf_eval_bad_direction 2 "" brdf eval --wi 0,x,1 --wo 0,0,1)
# Model names: an unknown one is a usage error naming the choices; sphere-mesh (the shipped UV
# sphere as triangles, bench trace's like-for-like row for Cycles) traces through Embree.
pbr_cli_test(unknown_model 2 "unknown model 'cube' \\(use sphere, sphere-mesh, shaderball"
             render --model cube --size 16x16 --out "${cli_dir}/cube.png")
pbr_cli_test(trace_sphere_mesh 0 "" trace --model sphere-mesh --size 16x16 --spp 4 --no-progress
             --out "${cli_dir}/sphere_mesh.exr")
pbr_cli_test(brdf_unknown_key 2 "unknown material key 'foo'" brdf --set foo=1)
pbr_cli_test(brdf_out_of_range 2 "outside \\[0, 1\\]" brdf --set roughness=3)
pbr_cli_test(brdf_unknown_preset 2 "no_such_preset" brdf --material no_such_preset)
pbr_cli_test(brdf_malformed_json 2 "malformed.json" brdf --material "${cli_dir}/malformed.json")
pbr_cli_test(brdf_json_out_of_range 2 "out_of_range.json" brdf --material "${cli_dir}/out_of_range.json")
pbr_cli_test(brdf_json_unknown_key 2 "shininess" brdf --material "${cli_dir}/unknown_key.json")
# The report writes both CSVs into --out (and nothing half-written on failure: atomic writes).
add_test(NAME cli_brdf_writes_csv
         COMMAND sh -c "rm -rf \"$1\" && \"$0\" brdf --material velvet --samples 256 --out \"$1\" >/dev/null && test -s \"$1/albedo.csv\" && test -s \"$1/slices.csv\""
                 $<TARGET_FILE:pbrview> "${cli_dir}/brdf_out")
# Every shipped preset loads.
file(GLOB presets "${PROJECT_SOURCE_DIR}/assets/materials/*.json")
foreach(preset IN LISTS presets)
    get_filename_component(name "${preset}" NAME_WE)
    pbr_cli_test(preset_${name} 0 "f = " brdf eval --material ${name} --wi 0,0,1 --wo 0.6,0,0.8)
endforeach()
# README command 1 without a display: the default scene rendered headless, and the path printed.
add_test(NAME cli_default_headless
         COMMAND sh -c "env -u DISPLAY -u WAYLAND_DISPLAY \"$0\" && test -s \"$(dirname \"$0\")/default.png\""
                 $<TARGET_FILE:pbrview>)
set_tests_properties(cli_default_headless PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*default.png")
# The IBL cache from the command line, in a folder of its own (ctest turns the cache off for
# every other test): a render stores one entry, a second render hits it and writes the same
# pixels (pbrview diff exit 0 = pass at RMSE 0), and --no-cache or PBRVIEW_NO_CACHE=1 write none.
add_test(NAME cli_ibl_cache_store_hit_and_off
         COMMAND sh -c "d=\"$1\"; rm -rf \"$d\" && mkdir -p \"$d\" && export XDG_CACHE_HOME=\"$d/xdg\" PBRVIEW_NO_CACHE=0 && \"$0\" render --size 32x32 --no-cache --out \"$d/off.png\" && test ! -d \"$d/xdg/pbrview\" && PBRVIEW_NO_CACHE=1 \"$0\" render --size 32x32 --out \"$d/off2.png\" && test ! -d \"$d/xdg/pbrview\" && \"$0\" render --size 32x32 --out \"$d/miss.png\" && test $(ls \"$d/xdg/pbrview\" | wc -l) -eq 1 && \"$0\" render --size 32x32 --out \"$d/hit.png\" && test $(ls \"$d/xdg/pbrview\" | wc -l) -eq 1 && \"$0\" diff \"$d/hit.png\" \"$d/off.png\" --metric rmse --fail 0"
                 $<TARGET_FILE:pbrview> "${cli_dir}/ibl_cache")
# `pbrview bench cycles` (Blender is not a build or test dependency): a missing Blender is a clear
# error (exit 1), and so are what it cannot compare. With Blender installed, a small run checks
# that the two renderers see the same scene: at 32x32 and 64 spp their images differ by relMAE
# 0.081-0.084 (measured: the Principled-vs-Disney difference, 0.057 at 128x128 and 256 spp, plus both
# renders' noise); a mirrored environment measured 0.96 (128x128), so the pattern demands < 0.2.
pbr_cli_test(bench_cycles_without_blender 1 "cannot run Blender.*apt-get install blender"
             bench cycles --blender /nonexistent/blender)
pbr_cli_test(bench_cycles_refuses_subsurface 2 "subsurface" bench cycles --material skin)
pbr_cli_test(bench_cycles_bad_spp 2 "comma-separated list" bench cycles --spp 16,x)
pbr_cli_test(bench_cycles_bad_segments 2 "--segments >= 3" bench cycles --segments 2)
find_program(PBR_BLENDER blender)
if(PBR_BLENDER)
    pbr_cli_test(bench_cycles_same_scene 0 "Scene check: .* relMAE 0\\.[01][0-9]* "
                 bench cycles --blender "${PBR_BLENDER}" --size 32 --spp 64)
    set_tests_properties(cli_bench_cycles_same_scene PROPERTIES LABELS "blender")
endif()
