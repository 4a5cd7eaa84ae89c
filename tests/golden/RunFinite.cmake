# One finite-output test: render to a linear HDR EXR (no tone mapping, which would hide infinities
# by clamping) and fail on any NaN or infinity. -D variables come from nacre_add_finite_test.

include("${CMAKE_CURRENT_LIST_DIR}/GoldenCommon.cmake")
if(NOT DEFINED STATS)
    message(FATAL_ERROR "RunFinite.cmake: -DSTATS=... is required")
endif()

nacre_golden_skip_unless_scene_exists()
if(SHOT_ARGS STREQUAL "")
    set(SHOT_ARGS "--tonemap|none")
else()
    set(SHOT_ARGS "--tonemap|none|${SHOT_ARGS}")
endif()
nacre_golden_render("${OUTPUT}")

execute_process(COMMAND "${STATS}" "${OUTPUT}" --require-finite RESULT_VARIABLE result)
if(result STREQUAL "1")
    message(FATAL_ERROR "${TEST_NAME}: the HDR render ${OUTPUT} holds NaN or infinite values")
elseif(NOT result STREQUAL "0")
    message(FATAL_ERROR "nacre-imgstats could not read ${OUTPUT} (exit ${result})")
endif()
