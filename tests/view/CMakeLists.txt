# Tests of nacre-view as a program (tests/view/viewer.py), in its scripted mode, each case one CTest
# test "view.<case>" run under `xvfb-run -a` (a virtual X server; GLFW gets a GLX 4.5 core context
# from llvmpipe there). Without xvfb-run they are reported as skipped, with the reason. They compare
# against nacre-shot and read pixels with nacre-pixels (tests/apps). The animation cases read Khronos
# sample models from NACRE_SHARED_ASSETS and are skipped, with the reason, where those are absent.
if(NOT TARGET nacre-view OR NOT TARGET nacre-shot OR NOT TARGET nacre-pixels)
    return()
endif()
if(NOT Python3_Interpreter_FOUND)
    message(STATUS "nacre-view program tests off: no Python 3 interpreter")
    return()
endif()
find_program(NACRE_XVFB_RUN xvfb-run)

set(NACRE_VIEW_TEST_OUTPUT "${PROJECT_BINARY_DIR}/test-output/view")
foreach(case matches-shot matches-shot-options orbit-changes gbuffer-views broken-scene bad-script no-display
        pick-material light-edit fly-moves shader-reload no-scene drop hidpi idle light-count culling-overlay light-placement
        shader-reload-env animation-matches-shot animation-time morph-weight animation-lights-camera
        animation-bad-script material-variant still-accumulates)
    set(script_command ${NACRE_PYTHON} -B ${CMAKE_CURRENT_SOURCE_DIR}/viewer.py
        --view $<TARGET_FILE:nacre-view> --shot $<TARGET_FILE:nacre-shot> --pixels $<TARGET_FILE:nacre-pixels>
        --source ${PROJECT_SOURCE_DIR} --shared ${NACRE_SHARED_ASSETS} --work ${NACRE_VIEW_TEST_OUTPUT})
    if(case STREQUAL "no-display" OR case STREQUAL "bad-script" OR case STREQUAL "animation-bad-script")
        add_test(NAME view.${case} COMMAND ${script_command} ${case})  # no X server wanted
    elseif(NACRE_XVFB_RUN AND case STREQUAL "hidpi")
        # -noreset: the root window's Xft.dpi, set by the test with xprop, must outlive xprop's connection.
        add_test(NAME view.${case} COMMAND ${NACRE_XVFB_RUN} -a -s "-screen 0 1024x768x24 -noreset" ${script_command} ${case})
    elseif(NACRE_XVFB_RUN)
        add_test(NAME view.${case} COMMAND ${NACRE_XVFB_RUN} -a -s "-screen 0 1024x768x24" ${script_command} ${case})
    else()
        add_test(NAME view.${case} COMMAND ${script_command} --skip "xvfb-run not found (Debian package xvfb)" ${case})
    endif()
    # One virtual X server at a time: xvfb-run -a picks a free display number racily.
    set_tests_properties(view.${case} PROPERTIES LABELS "gl;window" TIMEOUT 120 SKIP_RETURN_CODE 77 RESOURCE_LOCK xvfb)
endforeach()
