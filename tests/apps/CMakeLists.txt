# Tests of nacre-shot as a program: exit statuses, messages, which files it writes (or, on bad
# input, does not), --json, and what its outputs hold. Each case is one CTest test
# "apps.<script>.<case>" running tests/apps/<script>.py CASE (Python 3 standard library only; see
# shotlib.py). They all run nacre-shot, which makes a GL context for everything but rejected input,
# so they carry the "gl" label.
if(NOT TARGET nacre-shot)
    return()
endif()
if(NOT Python3_Interpreter_FOUND)
    message(STATUS "nacre-shot program tests off: no Python 3 interpreter")
    return()
endif()

# nacre-pixels IMAGE: every pixel as text, for the scripts (they read PNG and EXR through it).
add_executable(nacre-pixels PixelsMain.cpp)
target_link_libraries(nacre-pixels PRIVATE nacre::image nacre_warnings)

set(NACRE_APPS_TEST_OUTPUT "${PROJECT_BINARY_DIR}/test-output/apps")

# nacre_add_shot_tests(<script> <case>...): apps.<script>.<case> for each case.
function(nacre_add_shot_tests script)
    string(REPLACE "_" "-" group "${script}")
    foreach(case IN LISTS ARGN)
        add_test(NAME apps.${group}.${case}
            # -B: no __pycache__ of shotlib.py in the source tree.
            COMMAND ${NACRE_PYTHON} -B ${CMAKE_CURRENT_SOURCE_DIR}/${script}.py
                --shot $<TARGET_FILE:nacre-shot>
                --pixels $<TARGET_FILE:nacre-pixels>
                --source ${PROJECT_SOURCE_DIR}
                --work ${NACRE_APPS_TEST_OUTPUT}/${group}
                ${case})
        # 77: a case this machine cannot run (it prints "SKIPPED: <why>"), as in tests/golden.
        set_tests_properties(apps.${group}.${case} PROPERTIES LABELS gl TIMEOUT 120 SKIP_RETURN_CODE 77)
    endforeach()
endfunction()

# Bad input: exit 2, a message naming the file and the fault, no output file.
nacre_add_shot_tests(bad_input control missing-file malformed-json glb-bad-magic glb-truncated
    accessor-outside-view index-out-of-range texture-out-of-range required-extension image-decode uri-escape
    scene-index camera-index camera-index-without-context)
# Limits a file meets before it is allocated (docs/reliability.md).
nacre_add_shot_tests(limits image-pixels total-image-pixels buffer-bytes node-depth gpu-bytes accessor-bytes
    shared-accessor-bomb pixel-bomb report)
# Bad command lines: exit 2 with the usage text.
nacre_add_shot_tests(usage control unknown-option size-zero size-missing-value output-jpg aov-unknown aov-png
    forward-aov light-culling-unknown)
# Rendered anyway, with a message on stderr.
nacre_add_shot_tests(render_warnings clean optional-extension blend default-light no-default-light)
# No GL context: exit 3 naming every attempt; EGL and OSMesa render the same pixels.
nacre_add_shot_tests(context egl-without-driver egl-without-vendor no-backend-works osmesa-without-dri
    backends-agree)
# --json and --repeat.
nacre_add_shot_tests(json_report single repeat messages-on-stderr forward light-volumes samples)
# Anti-aliasing against exact coverage (docs/antialiasing.md).
nacre_add_shot_tests(antialiasing default-png fxaa-png)
# Specular anti-aliasing through the roughness AOV (docs/antialiasing.md).
nacre_add_shot_tests(specular_aa plane sphere)
# EXR radiance, the AOVs, and the PNG display options.
nacre_add_shot_tests(outputs exr-radiance aov-position aov-normal aov-albedo aov-roughness aov-metallic
    aov-depth aov-emissive emissive-strength aov-light-count exposure tonemap size)
# Motion (docs/motion.md): analytic skin and morph through the position AOV, far from the origin,
# sequences, --json, refused command lines.
nacre_add_shot_tests(motion skin-bend skin-eight-influences morph-lift far-from-origin sequence json instancing
    unknown-animation animation-without-time sequence-without-frame-number time-and-range)
# KHR_materials_variants: --variant, --json, refusals.
nacre_add_shot_tests(variants selects json unknown bad-mapping)
# Points and lines: drawn, unlit without normals, strips and loops as segments.
nacre_add_shot_tests(primitive_modes unlit-lines strips-and-loops points lit-lines)
nacre_add_shot_tests(environment unreadable sanitized cache cache-not-writable specular-from-sh left-out)

# nacre-bench's quality knobs at 160x90, one frame each (docs/quality-knobs.md): rows for every knob,
# finite errors, 0 at the reference setting, the SH error falling with the order, one SVG panel per knob.
if(TARGET nacre-bench)
    add_test(NAME apps.bench.knobs
        COMMAND ${NACRE_PYTHON} -B ${CMAKE_CURRENT_SOURCE_DIR}/bench_knobs.py
            --bench $<TARGET_FILE:nacre-bench> --shared ${NACRE_SHARED_ASSETS}
            --work ${NACRE_APPS_TEST_OUTPUT}/bench-knobs)
    set_tests_properties(apps.bench.knobs PROPERTIES LABELS gl TIMEOUT 120 SKIP_RETURN_CODE 77)
    # Its scene rounds at 128x72 (docs/lights.md): rows, the ratios within a round, forward rows.
    add_test(NAME apps.bench.scenes
        COMMAND ${NACRE_PYTHON} -B ${CMAKE_CURRENT_SOURCE_DIR}/bench_scenes.py
            --bench $<TARGET_FILE:nacre-bench> --assets ${PROJECT_SOURCE_DIR}/assets
            --work ${NACRE_APPS_TEST_OUTPUT}/bench-scenes)
    set_tests_properties(apps.bench.scenes PROPERTIES LABELS gl TIMEOUT 120 SKIP_RETURN_CODE 77)
endif()
# The pyrender peer's lit DamagedHelmet (docs/performance.md): nacre-shot reads its camera and lights;
# without pyrender the script compares nothing and says so.
add_test(NAME apps.bench.pyrender-peer-scene
    COMMAND ${NACRE_PYTHON} -B ${CMAKE_CURRENT_SOURCE_DIR}/pyrender_peer_scene.py
        --peer ${PROJECT_SOURCE_DIR}/apps/bench/pyrender_peer.py --shot $<TARGET_FILE:nacre-shot>
        --shared ${NACRE_SHARED_ASSETS} --work ${NACRE_APPS_TEST_OUTPUT}/pyrender-peer)
set_tests_properties(apps.bench.pyrender-peer-scene PROPERTIES LABELS gl TIMEOUT 120 SKIP_RETURN_CODE 77)
