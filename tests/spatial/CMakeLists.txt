nacre_add_gtest(NAME spatial_tests
    SOURCES
        CullTest.cpp
        RefitTest.cpp
        TriangleTest.cpp
        RayTest.cpp
        SahTest.cpp
        PixelRayTest.cpp
    DEPS nacre::spatial)

# The frame's culling and --pick, through nacre-shot (label "gl": they make a context).
if(TARGET nacre-shot AND TARGET nacre-imgstats)
    # The many-object city (assets/many, 10 000 towers): culling must keep some but far fewer than all.
    add_test(NAME spatial.many-objects-culled
        COMMAND ${CMAKE_COMMAND} -DSHOT=$<TARGET_FILE:nacre-shot> -DSCENE=${PROJECT_SOURCE_DIR}/assets/many/city.gltf
            -DOUTPUT=${CMAKE_BINARY_DIR}/test-output/spatial/city.png -DMIN_TOTAL=10000 -DMAX_VISIBLE_PERCENT=20
            -P ${CMAKE_CURRENT_SOURCE_DIR}/RunCullCount.cmake)
    set_tests_properties(spatial.many-objects-culled PROPERTIES LABELS gl TIMEOUT 300)

    if(Python3_Interpreter_FOUND)
        set(pick_script ${CMAKE_CURRENT_SOURCE_DIR}/pick_test.py)
        set(pick_output ${CMAKE_BINARY_DIR}/test-output/spatial)
        # A sphere of the default scene and its ground; the analytic sphere and the empty corner
        # (orthographic camera); a tower of the city.
        add_test(NAME spatial.pick-default
            COMMAND ${NACRE_PYTHON} ${pick_script} $<TARGET_FILE:nacre-shot> $<TARGET_FILE:nacre-imgstats>
                ${PROJECT_SOURCE_DIR}/assets/default/default.gltf 400x300 ${pick_output}/default
                200,150=dielectric-red-r050 5,5=ground 120,100=*)
        add_test(NAME spatial.pick-orthographic-and-nothing
            COMMAND ${NACRE_PYTHON} ${pick_script} $<TARGET_FILE:nacre-shot> $<TARGET_FILE:nacre-imgstats>
                ${PROJECT_SOURCE_DIR}/assets/analytic/metal-r03-directional.gltf 256x256 ${pick_output}/analytic
                128,128=unit-sphere 40,200=unit-sphere 0,0=- 255,255=-)
        add_test(NAME spatial.pick-many
            COMMAND ${NACRE_PYTHON} ${pick_script} $<TARGET_FILE:nacre-shot> $<TARGET_FILE:nacre-imgstats>
                ${PROJECT_SOURCE_DIR}/assets/many/city.gltf 400x300 ${pick_output}/many
                200,250=* 320,140=* 100,20=-)
        set_tests_properties(spatial.pick-default spatial.pick-orthographic-and-nothing spatial.pick-many
            PROPERTIES LABELS gl TIMEOUT 300)
    endif()
endif()
