# Stiff cases (assets/stiff/ and spheres built in code): finite, bright enough, saturating, and equal
# to the CPU twins of the shading formulas. See docs/numerics.md.
nacre_add_gtest(NAME stiff_tests GL SOURCES StiffFrames.cpp StiffScenesGLTest.cpp MaterialExtremesGLTest.cpp
    DEPS nacre::render nacre::shading nacre::image nacre_app_common nacre_test_support)

# Issue 8, the stability suite (`ctest -R '^stability\.'`): the extreme case of every stage. The new
# cases (StabilityGLTest.cpp, StabilityLoaderGLTest.cpp) are the `stability` binary (stability.<suite>.<test>);
# the cases that already lived in other binaries run through stability.* wrappers; the stiff image tests
# of this directory (finite.stiff-*, stiff.bright-*) carry the label `stability` as well (a discovered
# gtest can carry one label only). docs/numerics.md §4 lists every case, its assertion and its figure.
find_package(nlohmann_json REQUIRED)
add_executable(stability StiffFrames.cpp StabilityGLTest.cpp StabilityLoaderGLTest.cpp ../scene/GltfWriter.cpp)
target_link_libraries(stability PRIVATE nacre::render nacre::shading nacre::geometry nacre::image nacre_app_common
    nacre_test_support nacre_tinygltf nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main nacre_warnings)
target_compile_definitions(stability PRIVATE
    NACRE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    NACRE_SHARED_ASSETS="${NACRE_SHARED_ASSETS}"
    NACRE_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
gtest_discover_tests(stability DISCOVERY_MODE PRE_TEST TEST_PREFIX "stability." PROPERTIES LABELS gl)

# stability.<name>: a test binary of another directory run on the stability cases it holds.
function(stability_gtest name target filter)
    if(TARGET ${target})
        add_test(NAME stability.${name} COMMAND ${target} --gtest_filter=${filter})
        set_tests_properties(stability.${name} PROPERTIES LABELS "stability")
    endif()
endfunction()
# Roughness 0/1 x metallic 0/1 against the CPU BRDF, the stiff scenes (light on a surface, 1e5 lux, 1e6 cd,
# degenerate triangles, zero-length normals and tangents, grazing plane), float-overflowing lights.
stability_gtest(stiff-scenes stiff_tests "*")
# Environment: a map black but for a 1e6 texel, an all-black map (NaN texels: apps.environment.sanitized).
stability_gtest(environment-stiff-maps render_tests "EnvironmentGLTest.StiffMapsStayFiniteAndNonNegative")
stability_gtest(loader-index-out-of-range scene_tests "Validation.IndexValueAtOrPastTheVertexCount:Validation.IndexOutOfRangeForEveryKindOfReference")
stability_gtest(geometry-degenerate geometry_tests
    "FlatNormals.ZeroAreaTrianglesGetAStableFiniteNormal:Sanitize.*:Tangents.DegenerateUvs*:Tangents.ZeroAreaTriangles*:SmoothNormals.IsolatedAndDegenerateVerticesStayFinite")
stability_gtest(look-at-parallel-up math_tests "LookAtTest.UpParallelToViewDirectionStaysOrthonormal")
if(TARGET nacre-shot AND TARGET nacre-pixels AND Python3_Interpreter_FOUND)
    foreach(case index-out-of-range)
        add_test(NAME stability.bad-input.${case}
            COMMAND ${NACRE_PYTHON} -B ${PROJECT_SOURCE_DIR}/tests/apps/bad_input.py --shot $<TARGET_FILE:nacre-shot>
                --pixels $<TARGET_FILE:nacre-pixels> --source ${PROJECT_SOURCE_DIR}
                --work ${PROJECT_BINARY_DIR}/test-output/stability/bad-input ${case})
        set_tests_properties(stability.bad-input.${case} PROPERTIES LABELS "gl;stability" TIMEOUT 120 SKIP_RETURN_CODE 77)
    endforeach()
    add_test(NAME stability.environment-nan-texels
        COMMAND ${NACRE_PYTHON} -B ${PROJECT_SOURCE_DIR}/tests/apps/environment.py --shot $<TARGET_FILE:nacre-shot>
            --pixels $<TARGET_FILE:nacre-pixels> --source ${PROJECT_SOURCE_DIR}
            --work ${PROJECT_BINARY_DIR}/test-output/stability/environment sanitized)
    set_tests_properties(stability.environment-nan-texels PROPERTIES LABELS "gl;stability" TIMEOUT 120 SKIP_RETURN_CODE 77)
endif()

if(NOT TARGET nacre-shot OR NOT TARGET nacre-imgstats OR NOT TARGET nacre-imgcrop)
    message(STATUS "Stiff image tests off: no nacre-shot, nacre-imgstats or nacre-imgcrop target")
    return()
endif()
include(${PROJECT_SOURCE_DIR}/cmake/NacreGolden.cmake)

# Every G-buffer AOV of every stiff scene is finite (finite.stiff-<scene>-aov-<aov>, EXR).
set(stiff_scenes material-extremes grazing-plane light-on-surface sun-100000-lux point-1e6-cd
    degenerate-triangles zero-normals-tangents)
foreach(scene IN LISTS stiff_scenes)
    foreach(aov position normal albedo roughness metallic depth emissive)
        nacre_add_finite_test(NAME stiff-${scene}-aov-${aov} SCENE assets/stiff/${scene}.gltf ARGS --aov ${aov})
    endforeach()
endforeach()
foreach(aov position normal depth)
    nacre_add_finite_test(NAME stiff-grazing-plane-in-plane-aov-${aov} SCENE assets/stiff/grazing-plane.gltf
        ARGS --camera 1 --aov ${aov})
endforeach()

# stiff.bright-<name>: the EXR's brightest value is at least MIN_MAX, and the PNG is white there
# (RunBright.cmake). The bounds are the diffuse lobe alone, (1 - F) albedo E / pi with (1 - F) and the
# sRGB8 albedo rounding bounded by 0.943 (the specular lobe only adds):
#  - sun-100000-lux: the rough sphere (albedo 0.9) facing the sun within 8 degrees (cos >= 0.99):
#    0.943 * 0.99 * 0.9 * 1e5 / pi = 26 750 (measured: 5.6e6, the mirror sphere's highlight);
#  - point-1e6-cd: the floor (albedo 0.5) under the 1e6 cd light 5 cm above it, at the pixel nearest
#    the foot (within 2 cm, d <= 5.39 cm): E >= 1e6 * 0.05 / 0.0539^3 = 3.2e8 lux, L >= 4.8e7
#    (measured 6.35e7);
#  - light-on-surface: beside the 5 cd light on the ball's top vertex, where the 1 cm clamp bounds
#    1/d^2 by 1e4: at least 10, which PBR Neutral shows as white (measured 250).
function(stiff_bright_test name scene min_max)
    _nacre_golden_common_args(common "stiff-bright-${name}" "${scene}" FALSE "${ARGN}")
    add_test(NAME stiff.bright-${name}
        COMMAND ${CMAKE_COMMAND} ${common}
            "-DSTATS=$<TARGET_FILE:nacre-imgstats>"
            "-DCROP_TOOL=$<TARGET_FILE:nacre-imgcrop>"
            "-DOUTPUT=${PROJECT_BINARY_DIR}/test-output/stiff/${name}.exr"
            "-DMIN_MAX=${min_max}" "-DMIN_DISPLAY=0.99"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/RunBright.cmake")
    _nacre_golden_test_properties(stiff.bright-${name})
endfunction()
stiff_bright_test(sun-100000-lux assets/stiff/sun-100000-lux.gltf 26750)
stiff_bright_test(sun-100000-lux-no-default-light assets/stiff/sun-100000-lux.gltf 26750 --no-default-light)
stiff_bright_test(point-1e6-cd assets/stiff/point-1e6-cd.gltf 4.8e7)
stiff_bright_test(light-on-surface assets/stiff/light-on-surface.gltf 10)

# The finite and bright image tests above are stability cases too.
get_property(stiff_image_tests DIRECTORY PROPERTY TESTS)
foreach(test IN LISTS stiff_image_tests)
    if(test MATCHES "^(finite\\.stiff-|stiff\\.bright-)")
        set_property(TEST ${test} APPEND PROPERTY LABELS stability)
    endif()
endforeach()
