# One "bright values neither wrap nor turn black" test, through the real binaries (cmake -P):
#  1. nacre-shot SCENE -> EXR with --tonemap none: finite, no negative value, and the brightest color
#     value at least MIN_MAX (the lower bound physics gives for the scene's light and material);
#  2. the same scene -> PNG (exposure 0, PBR Neutral, sRGB: nacre-shot's defaults): at the EXR's
#     brightest pixel every color channel is at least MIN_DISPLAY (saturated white, not wrapped dark);
#  3. the check can fail: a 16x16 crop of the EXR's top-left corner (background, black) must fail
#     the same --require-max-at-least (nacre-imgstats exit 1).
# -D: TEST_NAME SHOT SCENE SKIP_CODE OUTPUT (EXR path) STATS CROP_TOOL MIN_MAX MIN_DISPLAY [SHOT_ARGS]

include("${CMAKE_CURRENT_LIST_DIR}/../golden/GoldenCommon.cmake")
foreach(required STATS CROP_TOOL MIN_MAX MIN_DISPLAY)
    if(NOT DEFINED ${required})
        message(FATAL_ERROR "RunBright.cmake: -D${required}=... is required")
    endif()
endforeach()
if(NOT DEFINED SHOT_ARGS)
    set(SHOT_ARGS "")
endif()
nacre_golden_skip_unless_scene_exists()

set(extra "${SHOT_ARGS}")
if(extra STREQUAL "")
    set(SHOT_ARGS "--tonemap|none")
else()
    set(SHOT_ARGS "--tonemap|none|${extra}")
endif()
nacre_golden_render("${OUTPUT}")

execute_process(COMMAND "${STATS}" "${OUTPUT}" --require-finite --require-non-negative --require-max-at-least
                        "${MIN_MAX}"
                OUTPUT_VARIABLE stats RESULT_VARIABLE result)
message("${stats}")
if(NOT result STREQUAL "0")
    message(FATAL_ERROR "${TEST_NAME}: the HDR render ${OUTPUT} is not finite, has negative values, or its brightest "
                        "value is below the physical lower bound ${MIN_MAX} (nacre-imgstats exit ${result})")
endif()
if(NOT stats MATCHES "color-max=[^ ]+ at \\(([0-9]+),([0-9]+)\\)")
    message(FATAL_ERROR "${TEST_NAME}: no brightest pixel in nacre-imgstats' output")
endif()
set(x "${CMAKE_MATCH_1}")
set(y "${CMAKE_MATCH_2}")

string(REGEX REPLACE "\\.exr$" ".png" display "${OUTPUT}")
set(SHOT_ARGS "${extra}")
nacre_golden_render("${display}")
execute_process(COMMAND "${STATS}" "${display}" --pixel ${x} ${y} OUTPUT_VARIABLE shown RESULT_VARIABLE result)
message("${shown}")
if(NOT result STREQUAL "0" OR NOT shown MATCHES "pixel \\([0-9]+,[0-9]+\\): ([^ ]+) ([^ ]+) ([^ \n]+)")
    message(FATAL_ERROR "${TEST_NAME}: could not read pixel (${x},${y}) of ${display}")
endif()
foreach(channel "${CMAKE_MATCH_1}" "${CMAKE_MATCH_2}" "${CMAKE_MATCH_3}")
    if(channel LESS MIN_DISPLAY)
        message(FATAL_ERROR "${TEST_NAME}: the display image shows ${channel} (< ${MIN_DISPLAY}) at the brightest "
                            "radiance pixel (${x},${y}): bright light must saturate to white, not wrap")
    endif()
endforeach()

string(REGEX REPLACE "\\.exr$" ".corner.exr" corner "${OUTPUT}")
execute_process(COMMAND "${CROP_TOOL}" "${OUTPUT}" "${corner}" 0 0 16 16 RESULT_VARIABLE result)
if(NOT result STREQUAL "0")
    message(FATAL_ERROR "${TEST_NAME}: nacre-imgcrop failed (exit ${result})")
endif()
execute_process(COMMAND "${STATS}" "${corner}" --require-max-at-least "${MIN_MAX}" RESULT_VARIABLE result)
if(NOT result STREQUAL "1")
    message(FATAL_ERROR "${TEST_NAME}: the self-check failed: a black crop passed --require-max-at-least ${MIN_MAX} "
                        "(exit ${result}); the brightness check cannot fail")
endif()
message("${TEST_NAME}: brightest ${x},${y} passes ${MIN_MAX}; the black corner fails it, as it must")
