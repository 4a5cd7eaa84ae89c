nacre_add_gtest(NAME render_tests GL SOURCES AnalyticSphereGLTest.cpp DisplayTransformGLTest.cpp EnvironmentGLTest.cpp LightCullingGLTest.cpp
    ForwardGLTest.cpp LightCountAovGLTest.cpp CullingOverlayGLTest.cpp UnlitGLTest.cpp ClearcoatGLTest.cpp SheenGLTest.cpp AnisotropyGLTest.cpp IridescenceGLTest.cpp
    MaterialTwinFrame.cpp IdsAovGLTest.cpp SupersamplingGLTest.cpp FxaaGLTest.cpp
    DEPS nacre::render nacre::shading nacre::environment nacre::geometry nacre_app_common nacre_test_support)
# The frame plan and the material maps packing, with no GL context.
nacre_add_gtest(NAME render_plan_tests SOURCES FramePlanTest.cpp MetallicRoughnessInAlphaTest.cpp SubpixelJitterTest.cpp FrameStatsTest.cpp UnitNormalTexelsTest.cpp DEPS nacre::render nacre_test_names)
