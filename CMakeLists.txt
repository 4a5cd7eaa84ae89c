cmake_minimum_required(VERSION 3.25)
project(Nacre VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Where the Khronos sample models and HDR maps live. Tests that need them are skipped, with the
# reason, when this folder is absent (a user's fresh clone); the project's own tests never need it.
set(NACRE_SHARED_ASSETS "${CMAKE_SOURCE_DIR}/../shared/assets" CACHE PATH
    "Folder holding gltf/ (Khronos sample models) and hdr/ (environment maps)")

option(NACRE_BUILD_TESTS "Build the tests" ON)
option(NACRE_BUILD_BENCH "Build nacre-bench (Google Benchmark)" ON)
# The Python module (python/, docs/python.md), linked from the same static libraries: they are built
# position-independent for it (x86-64: no measurable cost; nacre-bench before and after in
# docs/python.md).
option(NACRE_BUILD_PYTHON "Build the Python module into build/python (pybind11)" ON)
if(NACRE_BUILD_PYTHON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
# scripts/fuzz.sh's build (clang-14 only): every library instrumented for libFuzzer, ASan and UBSan,
# and the fuzz-* targets of fuzz/ (docs/reliability.md).
option(NACRE_FUZZ "Build the libFuzzer targets (clang, ASan, UBSan)" OFF)
if(NACRE_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "NACRE_FUZZ needs clang (scripts/fuzz.sh configures it)")
    endif()
    set(NACRE_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined)
    add_compile_options(-fsanitize=fuzzer-no-link ${NACRE_FUZZ_SANITIZERS} -fno-omit-frame-pointer)
    add_link_options(${NACRE_FUZZ_SANITIZERS})
endif()

include(cmake/NacreWarnings.cmake)
include(cmake/NacreDependencies.cmake)
include(cmake/NacrePython.cmake)

enable_testing()

add_subdirectory(engine)
add_subdirectory(shaders)
add_subdirectory(apps)
if(NACRE_BUILD_PYTHON)
    add_subdirectory(python)
endif()
if(NACRE_BUILD_TESTS)
    add_subdirectory(tests)
endif()
if(NACRE_FUZZ)
    add_subdirectory(fuzz)
endif()
