# The Python module (docs/python.md): nacre/_nacre (pybind11) and the package's Python files, laid out
# in build/python/nacre so that PYTHONPATH=build/python imports it; setup.py builds the same target for
# `pip install .`. The shaders are read from the source tree (gl::defaultShaderRoot); an installed
# package carries its own copy (setup.py) and passes it.
set(PYBIND11_FINDPYTHON ON)
find_package(Python3 3.10 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG)
if(NOT pybind11_FOUND)
    message(FATAL_ERROR "pybind11 not found: run scripts/install-deps.sh (Debian's pybind11-dev), "
                        "or configure with -DNACRE_BUILD_PYTHON=OFF")
endif()

set(NACRE_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/nacre)
pybind11_add_module(nacre_python MODULE src/Module.cpp src/Engine.cpp src/Outputs.cpp src/RenderThread.cpp)
set_target_properties(nacre_python PROPERTIES OUTPUT_NAME _nacre LIBRARY_OUTPUT_DIRECTORY ${NACRE_PYTHON_PACKAGE_DIR})
target_include_directories(nacre_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# GCC 12 at -O2 reports "potential null pointer dereference" inside libstdc++'s own vector and
# hashtable code as pybind11's casters instantiate it (not in Nacre's code: every report points into
# /usr/include/c++/12); the binding file alone is built without that warning.
set_source_files_properties(src/Module.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
target_link_libraries(nacre_python PRIVATE nacre_app_common nacre::render nacre::scene nacre::gl nacre::math
    nacre_warnings)

# The package's Python files, copied beside the module at every build.
set(package_files __init__.py dask.py)
foreach(file ${package_files})
    add_custom_command(TARGET nacre_python POST_BUILD
        COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/nacre/${file}
                ${NACRE_PYTHON_PACKAGE_DIR}/${file})
endforeach()
