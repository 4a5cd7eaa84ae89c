# Stiff cases (assets/stiff/ and spheres built in code): finite, bright enough, saturating, and equal
# to the CPU twins of the shading formulas. See docs/numerics.md.
nacre_add_gtest(NAME stiff_tests GL SOURCES StiffFrames.cpp StiffScenesGLTest.cpp MaterialExtremesGLTest.cpp
    DEPS nacre::render nacre::shading nacre::image nacre_app_common nacre_test_support)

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
