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
