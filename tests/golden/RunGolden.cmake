# One golden-image test: render, then compare with the committed golden (or, with
# NACRE_UPDATE_GOLDENS=1 in the environment, replace the golden). Arguments come as -D variables from
# nacre_add_golden_test (cmake/NacreGolden.cmake).

include("${CMAKE_CURRENT_LIST_DIR}/GoldenCommon.cmake")
foreach(required COMPARE GOLDEN DIFF FAIL FAIL_FRACTION HARD_FAIL)
    if(NOT DEFINED ${required})
        message(FATAL_ERROR "RunGolden.cmake: -D${required}=... is required")
    endif()
endforeach()

nacre_golden_skip_unless_scene_exists()
file(REMOVE "${DIFF}")

if(CROP STREQUAL "")
    nacre_golden_render("${OUTPUT}")
else()
    string(REGEX REPLACE "\\.png$" ".full.png" full "${OUTPUT}")
    nacre_golden_render("${full}")
    string(REPLACE "|" ";" rect "${CROP}")
    file(REMOVE "${OUTPUT}")
    execute_process(COMMAND "${CROP_TOOL}" "${full}" "${OUTPUT}" ${rect} RESULT_VARIABLE result)
    if(NOT result STREQUAL "0")
        message(FATAL_ERROR "cropping ${full} to ${rect} failed (exit ${result})")
    endif()
endif()

if("$ENV{NACRE_UPDATE_GOLDENS}" STREQUAL "1" AND NOT GOLDEN_OF_ANOTHER)
    get_filename_component(folder "${GOLDEN}" DIRECTORY)
    file(MAKE_DIRECTORY "${folder}")
    file(COPY_FILE "${OUTPUT}" "${GOLDEN}")
    message("UPDATED: ${GOLDEN}")
    return()
endif()

if(NOT EXISTS "${GOLDEN}")
    message(FATAL_ERROR "golden image missing: ${GOLDEN}\n"
                        "This run's render is ${OUTPUT}. Look at it; if it is right, create the golden with\n"
                        "  scripts/update-goldens.sh <build dir> '${TEST_NAME}$'\n"
                        "and commit tests/golden/images/${TEST_NAME}.png (docs/testing.md).")
endif()

execute_process(COMMAND "${COMPARE}" "${OUTPUT}" "${GOLDEN}" --fail ${FAIL} --fail-fraction ${FAIL_FRACTION}
                        --hard-fail ${HARD_FAIL} --diff "${DIFF}"
                RESULT_VARIABLE result)
if(result STREQUAL "1")
    message(FATAL_ERROR "${TEST_NAME}: the render differs from the golden\n"
                        "  render:     ${OUTPUT}\n  golden:     ${GOLDEN}\n  difference: ${DIFF}\n"
                        "If the change is intended, regenerate with scripts/update-goldens.sh "
                        "<build dir> '${TEST_NAME}$' and commit the new golden.")
elseif(NOT result STREQUAL "0")
    message(FATAL_ERROR "nacre-imgcompare could not compare ${OUTPUT} with ${GOLDEN} (exit ${result})")
endif()
