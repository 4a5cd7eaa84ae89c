# The Python module's tests (pytest, Debian's python3-pytest), one CTest test per file:
# python.<file>. They import build/python's nacre and compare with the nacre-shot of the same build.
if(NOT TARGET nacre_python OR NOT TARGET nacre-shot OR NOT TARGET nacre-pixels)
    return()
endif()
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/test-output/python) # pytest makes --basetemp, not its parent
set(python_test_files outputs ids cameras render_calls dask pip_install)
foreach(file IN LISTS python_test_files)
    string(REPLACE "_" "-" name "${file}")
    add_test(NAME python.${name}
        # -B and no cache provider: nothing written into the source tree.
        COMMAND ${NACRE_PYTHON} -B -m pytest -q -p no:cacheprovider --basetemp=${PROJECT_BINARY_DIR}/test-output/python/${name}
                ${CMAKE_CURRENT_SOURCE_DIR}/test_${file}.py)
    # One at a time: python.pip-install brings nacre_python up to date in this build folder (a no-op
    # unless a source changed since the build), which must not replace the module under another test.
    set_tests_properties(python.${name} PROPERTIES LABELS gl TIMEOUT 300 RESOURCE_LOCK nacre_python_module
        ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;NACRE_SHOT=$<TARGET_FILE:nacre-shot>;NACRE_PIXELS=$<TARGET_FILE:nacre-pixels>;NACRE_SOURCE_DIR=${PROJECT_SOURCE_DIR};NACRE_BUILD_DIR=${PROJECT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")
endforeach()
