# The Python that runs the test scripts: Debian's own /usr/bin/python3 wherever it exists, so that an
# interpreter installed beside the system one (pyenv, a virtual environment, /usr/local) cannot hide
# what a fresh Debian 12 lacks or does differently. The scripts use the standard library only.
# Another interpreter on purpose: -DPython3_EXECUTABLE=/path/to/python3.
#
# NACRE_PYTHON is the interpreter itself rather than a launcher in front of it (a pyenv shim costs
# 0.2 s a start, and the suite starts Python a few hundred times).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python 3 for the test scripts (Debian's own by default)")
endif()
find_package(Python3 3.10 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sys; print(sys.executable)"
        OUTPUT_VARIABLE NACRE_PYTHON OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE python_result)
    if(NOT python_result EQUAL 0 OR NOT EXISTS "${NACRE_PYTHON}")
        set(NACRE_PYTHON ${Python3_EXECUTABLE})
    endif()
    message(STATUS "Test scripts run with ${NACRE_PYTHON} (Python ${Python3_VERSION})")
else()
    message(STATUS "No Python 3.10 or later: the script-driven tests are off")
endif()
