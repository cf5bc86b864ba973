# tests/gui: the previewer. Unit tests of its pieces (no display needed), and scripted runs of
# `pbrview gui` under Xvfb whose screenshots gui_image_tests inspects.
find_program(XVFB_RUN xvfb-run)

add_executable(gui_unit_tests unit_test.cpp)
target_link_libraries(gui_unit_tests PRIVATE pbr_app GTest::gtest_main)
target_compile_options(gui_unit_tests PRIVATE ${PBR_SHARED_WARNINGS})
gtest_discover_tests(gui_unit_tests TEST_PREFIX "gui." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)

# With no display, `pbrview gui` says so, points at `pbrview render` and exits 2.
add_test(NAME gui_no_display
         COMMAND sh -c "out=$(env -u DISPLAY -u WAYLAND_DISPLAY \"$0\" gui 2>&1); s=$?; echo \"$out\"; [ $s -eq 2 ] && echo \"$out\" | grep -q 'pbrview render'"
                 $<TARGET_FILE:pbrview>)
set_tests_properties(gui_no_display PROPERTIES TIMEOUT 30)

if(XVFB_RUN)
    set(gui_shot_dir "${CMAKE_CURRENT_BINARY_DIR}/shots")
    file(MAKE_DIRECTORY "${gui_shot_dir}")
    # name, the frame count, then the arguments after `pbrview gui`. One Xvfb at a time
    # (xvfb-run -a races when several pick a display number together).
    function(pbr_gui_shot name frames)
        # Another process on the machine (a second ctest, a developer's Xvfb) can take the display
        # number xvfb-run -a picked between its check and its start; the run is then retried,
        # only for that failure (GLFW cannot open the display), at most three times.
        add_test(NAME gui_shot_${name}
                 COMMAND sh -c "for try in 1 2 3; do out=$(\"$0\" -a -s '-screen 0 1280x1024x24' \"$@\" 2>&1); s=$?; echo \"$out\"; [ $s -eq 0 ] && exit 0; echo \"$out\" | grep -q 'GLFW: cannot initialise' || exit $s; sleep 1; done; exit 1"
                         "${XVFB_RUN}" $<TARGET_FILE:pbrview> gui
                         --size 1000x600 --frames ${frames} --screenshot "${gui_shot_dir}/${name}.png"
                         ${ARGN})
        set_tests_properties(gui_shot_${name} PROPERTIES FIXTURES_SETUP gui_shots
                             RESOURCE_LOCK xvfb TIMEOUT 120)
    endfunction()
    # Black solid background, so that the sphere's pixels are exactly the non-black ones.
    pbr_gui_shot(default 3 --set background=color:0,0,0)
    pbr_gui_shot(glossy 3 --set background=color:0,0,0 --set roughness=0.05)
    pbr_gui_shot(traced 3 --set background=color:0,0,0 --set view=trace)
    # The still view's refinement is shown once its 256 passes are in (app.cpp): frame 1 moves,
    # 2 is the live frame, 3-258 the passes.
    pbr_gui_shot(refined 262 --set background=color:0,0,0)

    # Bad input is reported before a window opens: exit 2, naming what was wrong.
    add_test(NAME gui_bad_material
             COMMAND sh -c "out=$(\"$0\" -a \"$1\" gui --frames 1 --material no_such_preset 2>&1); s=$?; echo \"$out\"; [ $s -eq 2 ] && echo \"$out\" | grep -q no_such_preset"
                     "${XVFB_RUN}" $<TARGET_FILE:pbrview>)
    add_test(NAME gui_bad_setting
             COMMAND sh -c "out=$(\"$0\" -a \"$1\" gui --frames 1 --set roughness=7 2>&1); s=$?; echo \"$out\"; [ $s -eq 2 ] && echo \"$out\" | grep -q roughness"
                     "${XVFB_RUN}" $<TARGET_FILE:pbrview>)
    set_tests_properties(gui_bad_material gui_bad_setting PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 60)

    add_executable(gui_image_tests image_test.cpp)
    target_link_libraries(gui_image_tests PRIVATE pbr_image GTest::gtest_main)
    target_compile_definitions(gui_image_tests PRIVATE PBR_GUI_SHOT_DIR="${gui_shot_dir}")
    gtest_discover_tests(gui_image_tests TEST_PREFIX "gui." DISCOVERY_TIMEOUT 60
                         PROPERTIES FIXTURES_REQUIRED gui_shots TIMEOUT 60)
else()
    message(STATUS "xvfb-run not found: the scripted GUI tests are skipped (apt install xvfb)")
endif()
