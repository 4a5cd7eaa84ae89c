# Golden-image tests: render a scene with nacre-shot and compare it with a committed PNG.
#
#   nacre_add_golden_test(NAME <name> SCENE <path> [NEEDS_SHARED] [ARGS <nacre-shot args>...]
#                         [FAIL T] [FAIL_FRACTION F] [HARD_FAIL H] [CROP X Y W H])
#
# Adds the CTest "golden.<name>" (label "image"), which runs tests/golden/RunGolden.cmake:
#   nacre-shot SCENE -o <build>/test-output/golden/<name>.png --size 400x300 ARGS...
# then nacre-imgcompare against tests/golden/images/<name>.png, writing <name>.diff.png on failure.
# SCENE is absolute or relative to the source folder. NEEDS_SHARED: SCENE lives under
# NACRE_SHARED_ASSETS and the test is skipped (reported as such, with the reason) when it is absent.
# CROP compares only that pixel rectangle of the render (the golden then holds just the crop).
# Defaults: FAIL 0.02 (about 5/255), FAIL_FRACTION 0.001, HARD_FAIL 0.25: llvmpipe renders the same
# bytes every run, so the goldens can be tight (docs/testing.md says why these numbers).
#
#   nacre_add_finite_test(NAME <name> SCENE <path> [NEEDS_SHARED] [ARGS <nacre-shot args>...])
#
# Adds "finite.<name>" (label "image"): renders SCENE to an HDR EXR with --tonemap none and fails when
# any value is NaN or infinite (nacre-imgstats --require-finite). No golden needed.
#
# With the environment variable NACRE_UPDATE_GOLDENS=1 the golden tests copy their render over the
# golden instead of comparing (scripts/update-goldens.sh does this).

set(NACRE_GOLDEN_SOURCE_DIR "${PROJECT_SOURCE_DIR}/tests/golden")
set(NACRE_GOLDEN_IMAGES_DIR "${NACRE_GOLDEN_SOURCE_DIR}/images")
set(NACRE_GOLDEN_OUTPUT_DIR "${PROJECT_BINARY_DIR}/test-output/golden")
# What ctest's SKIP_RETURN_CODE maps to "skipped" (77, as automake's convention).
set(NACRE_GOLDEN_SKIP_CODE 77)

# The shared part of both functions: -D arguments that locate the scene and pass nacre-shot's args.
function(_nacre_golden_common_args out_var name scene needs_shared shot_args)
    if(IS_ABSOLUTE "${scene}")
        set(scene_path "${scene}")
    else()
        set(scene_path "${PROJECT_SOURCE_DIR}/${scene}")
    endif()
    if(NOT needs_shared AND NOT EXISTS "${scene_path}")
        message(FATAL_ERROR "golden test ${name}: scene ${scene_path} does not exist "
                            "(mark it NEEDS_SHARED if it comes from NACRE_SHARED_ASSETS)")
    endif()
    # ';' would split the -D argument into several command-line arguments; '|' never appears in
    # nacre-shot's arguments and RunGolden.cmake turns it back into a list.
    list(JOIN shot_args "|" joined_args)
    set(${out_var}
        "-DTEST_NAME=${name}"
        "-DSHOT=$<TARGET_FILE:nacre-shot>"
        "-DSCENE=${scene_path}"
        "-DNEEDS_SHARED=$<BOOL:${needs_shared}>"
        "-DSHOT_ARGS=${joined_args}"
        "-DSKIP_CODE=${NACRE_GOLDEN_SKIP_CODE}"
        PARENT_SCOPE)
endfunction()

function(_nacre_golden_test_properties test)
    # SKIP_REGULAR_EXPRESSION as well as the code: CMake before 3.29 cannot exit a script with a
    # chosen code, so there the script fails with the SKIPPED line and the expression maps it.
    set_tests_properties(${test} PROPERTIES
        LABELS image
        SKIP_RETURN_CODE ${NACRE_GOLDEN_SKIP_CODE}
        SKIP_REGULAR_EXPRESSION "SKIPPED: "
        # Environment preprocessing is cached inside the build tree, never in the user's cache.
        ENVIRONMENT "NACRE_CACHE_DIR=${CMAKE_BINARY_DIR}/test-output/cache"
        TIMEOUT 300)
endfunction()

# GOLDEN_OF <name>: compare with test <name>'s golden instead of one of its own (a compressed twin of a
# model against the uncompressed model's golden); update-goldens never rewrites it from this test.
function(nacre_add_golden_test)
    cmake_parse_arguments(PARSE_ARGV 0 ARG "NEEDS_SHARED" "NAME;SCENE;FAIL;FAIL_FRACTION;HARD_FAIL;GOLDEN_OF"
        "ARGS;CROP")
    if(NOT ARG_NAME OR NOT ARG_SCENE)
        message(FATAL_ERROR "nacre_add_golden_test needs NAME and SCENE")
    endif()
    if(ARG_UNPARSED_ARGUMENTS)
        message(FATAL_ERROR "nacre_add_golden_test(${ARG_NAME}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
    endif()
    foreach(threshold FAIL FAIL_FRACTION HARD_FAIL)
        if(NOT DEFINED ARG_${threshold})
            set(ARG_${threshold} "")
        endif()
    endforeach()
    if(ARG_FAIL STREQUAL "")
        set(ARG_FAIL 0.02)
    endif()
    if(ARG_FAIL_FRACTION STREQUAL "")
        set(ARG_FAIL_FRACTION 0.001)
    endif()
    if(ARG_HARD_FAIL STREQUAL "")
        set(ARG_HARD_FAIL 0.25)
    endif()
    list(LENGTH ARG_CROP crop_length)
    if(NOT crop_length EQUAL 0 AND NOT crop_length EQUAL 4)
        message(FATAL_ERROR "nacre_add_golden_test(${ARG_NAME}): CROP takes X Y WIDTH HEIGHT")
    endif()
    list(JOIN ARG_CROP "|" crop)
    set(golden_name ${ARG_NAME})
    set(golden_shared 0)
    if(ARG_GOLDEN_OF)
        set(golden_name ${ARG_GOLDEN_OF})
        set(golden_shared 1)
    endif()

    _nacre_golden_common_args(common "${ARG_NAME}" "${ARG_SCENE}" "${ARG_NEEDS_SHARED}" "${ARG_ARGS}")
    add_test(NAME golden.${ARG_NAME}
        COMMAND ${CMAKE_COMMAND} ${common}
            "-DCOMPARE=$<TARGET_FILE:nacre-imgcompare>"
            "-DCROP_TOOL=$<TARGET_FILE:nacre-imgcrop>"
            "-DCROP=${crop}"
            "-DOUTPUT=${NACRE_GOLDEN_OUTPUT_DIR}/${ARG_NAME}.png"
            "-DGOLDEN=${NACRE_GOLDEN_IMAGES_DIR}/${golden_name}.png" "-DGOLDEN_OF_ANOTHER=${golden_shared}"
            "-DDIFF=${NACRE_GOLDEN_OUTPUT_DIR}/${ARG_NAME}.diff.png"
            "-DFAIL=${ARG_FAIL}" "-DFAIL_FRACTION=${ARG_FAIL_FRACTION}" "-DHARD_FAIL=${ARG_HARD_FAIL}"
            -P "${NACRE_GOLDEN_SOURCE_DIR}/RunGolden.cmake")
    _nacre_golden_test_properties(golden.${ARG_NAME})
endfunction()

function(nacre_add_finite_test)
    cmake_parse_arguments(PARSE_ARGV 0 ARG "NEEDS_SHARED" "NAME;SCENE" "ARGS")
    if(NOT ARG_NAME OR NOT ARG_SCENE)
        message(FATAL_ERROR "nacre_add_finite_test needs NAME and SCENE")
    endif()
    if(ARG_UNPARSED_ARGUMENTS)
        message(FATAL_ERROR "nacre_add_finite_test(${ARG_NAME}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
    endif()
    _nacre_golden_common_args(common "${ARG_NAME}" "${ARG_SCENE}" "${ARG_NEEDS_SHARED}" "${ARG_ARGS}")
    add_test(NAME finite.${ARG_NAME}
        COMMAND ${CMAKE_COMMAND} ${common}
            "-DSTATS=$<TARGET_FILE:nacre-imgstats>"
            "-DOUTPUT=${NACRE_GOLDEN_OUTPUT_DIR}/${ARG_NAME}.finite.exr"
            -P "${NACRE_GOLDEN_SOURCE_DIR}/RunFinite.cmake")
    _nacre_golden_test_properties(finite.${ARG_NAME})
endfunction()
