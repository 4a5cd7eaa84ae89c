# Checks of the repository itself, not of the engine.
if(NOT Python3_Interpreter_FOUND)
    return()
endif()
# No script or package named like a standard-library module (tests/repo/script_names.py says why).
add_test(NAME repo.script-names
    COMMAND ${NACRE_PYTHON} -B ${CMAKE_CURRENT_SOURCE_DIR}/script_names.py
        ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/scripts ${PROJECT_SOURCE_DIR}/apps)
add_test(NAME repo.script-names-self-test
    COMMAND ${NACRE_PYTHON} -B ${CMAKE_CURRENT_SOURCE_DIR}/script_names.py --self-test)
set_tests_properties(repo.script-names repo.script-names-self-test PROPERTIES LABELS cpu)

# Every C++ file formatted as .clang-format says (scripts/format.sh applies it). Without git or
# clang-format (a tarball, a machine without the package) it is skipped, with the reason.
find_program(NACRE_CLANG_FORMAT clang-format)
find_program(NACRE_GIT git)
if(NACRE_CLANG_FORMAT AND NACRE_GIT AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
    add_test(NAME repo.format COMMAND ${PROJECT_SOURCE_DIR}/scripts/format.sh --check)
    set_tests_properties(repo.format PROPERTIES LABELS cpu ENVIRONMENT CLANG_FORMAT=${NACRE_CLANG_FORMAT})
else()
    add_test(NAME repo.format COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: clang-format, git or the .git folder is absent")
    set_tests_properties(repo.format PROPERTIES LABELS cpu SKIP_REGULAR_EXPRESSION "SKIPPED")
endif()
