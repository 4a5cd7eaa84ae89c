# One library per folder, each with a narrow header; each folder's DEPS say what it builds on, and
# they never loop back (render, on top, builds on gl, scene, spatial, environment, shading and math;
# only the apps build on render). The README's Layout table says what each holds, docs/pipeline.md
# how render runs a frame.
function(nacre_add_library name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
    add_library(nacre_${name} STATIC ${ARG_SOURCES})
    add_library(nacre::${name} ALIAS nacre_${name})
    target_include_directories(nacre_${name} PUBLIC ${CMAKE_SOURCE_DIR}/engine)
    target_link_libraries(nacre_${name} PUBLIC ${ARG_DEPS} PRIVATE nacre_warnings ${ARG_PRIVATE_DEPS})
    target_compile_definitions(nacre_${name} PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
endfunction()

# NACRE_DEV_SKIP_MODULES: modules a developer's build leaves out while they are being written
# (never set in CI).
foreach(module math shading image environment scene geometry spatial gl render)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt AND NOT module IN_LIST NACRE_DEV_SKIP_MODULES)
        add_subdirectory(${module})
    endif()
endforeach()
