# Shared by RunGolden.cmake and RunFinite.cmake (cmake -P scripts, one per test run).

foreach(required TEST_NAME SHOT SCENE SKIP_CODE OUTPUT)
    if(NOT DEFINED ${required})
        message(FATAL_ERROR "${CMAKE_CURRENT_LIST_FILE}: -D${required}=... is required")
    endif()
endforeach()

# Skips (see SKIP_RETURN_CODE / SKIP_REGULAR_EXPRESSION in cmake/NacreGolden.cmake) when a shared
# sample model is absent, as it is in a fresh clone without /work/shared.
macro(nacre_golden_skip_unless_scene_exists)
    if(NEEDS_SHARED AND NOT EXISTS "${SCENE}")
        # message() without a mode prints the line as is (FATAL_ERROR would re-wrap it).
        message("SKIPPED: ${SCENE} not found (set NACRE_SHARED_ASSETS)")
        if(CMAKE_VERSION VERSION_GREATER_EQUAL 3.29)
            cmake_language(EXIT ${SKIP_CODE})
        endif()
        message(FATAL_ERROR "CMake ${CMAKE_VERSION} cannot exit with code ${SKIP_CODE}; ctest reports the "
                            "test as skipped because of the SKIPPED line above")
    endif()
endmacro()

# Runs nacre-shot SCENE -o <image> --size 400x300 <SHOT_ARGS>; fails the test with the command line
# and what nacre-shot's exit code means.
function(nacre_golden_render image)
    string(REPLACE "|" ";" shot_args "${SHOT_ARGS}")
    get_filename_component(folder "${image}" DIRECTORY)
    file(MAKE_DIRECTORY "${folder}")
    # A stale image from an earlier run must never be compared as if it were this run's.
    file(REMOVE "${image}")
    set(command "${SHOT}" "${SCENE}" -o "${image}" --size 400x300 ${shot_args})
    list(JOIN command " " printable)
    message("render: ${printable}")
    execute_process(COMMAND ${command} RESULT_VARIABLE result)
    if(NOT result STREQUAL "0")
        if(result STREQUAL "2")
            set(meaning "bad input: the scene or the arguments were rejected")
        elseif(result STREQUAL "3")
            set(meaning "no GL context: neither EGL nor OSMesa could be started")
        else()
            set(meaning "crashed or failed")
        endif()
        message(FATAL_ERROR "nacre-shot exited with ${result} (${meaning}) for ${TEST_NAME}")
    endif()
    if(NOT EXISTS "${image}")
        message(FATAL_ERROR "nacre-shot exited 0 but wrote no ${image}")
    endif()
endfunction()
