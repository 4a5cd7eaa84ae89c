# tests/ mirrors engine/. CPU tests (*Test.cpp) need no GL context; GL tests (*GLTest.cpp) make a
# headless one and carry the "gl" label. Image comparisons carry the "image" label.
include(GoogleTest)

# nacre_add_gtest(NAME name SOURCES ... DEPS ... [GL])
function(nacre_add_gtest)
    cmake_parse_arguments(ARG "GL" "NAME" "SOURCES;DEPS" ${ARGN})
    add_executable(${ARG_NAME} ${ARG_SOURCES})
    target_link_libraries(${ARG_NAME} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main nacre_warnings)
    target_compile_definitions(${ARG_NAME} PRIVATE
        NACRE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
        NACRE_SHARED_ASSETS="${NACRE_SHARED_ASSETS}"
        NACRE_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
    set(labels cpu)
    if(ARG_GL)
        set(labels gl)
    endif()
    gtest_discover_tests(${ARG_NAME} DISCOVERY_MODE PRE_TEST TEST_PREFIX "${ARG_NAME}." PROPERTIES LABELS "${labels}")
endfunction()

add_subdirectory(support)
foreach(module repo math shading tools image environment scene geometry spatial gl render apps golden stiff view python)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt AND NOT module IN_LIST NACRE_DEV_SKIP_MODULES)
        add_subdirectory(${module})
    endif()
endforeach()
