nacre_add_gtest(NAME render_tests GL SOURCES AnalyticSphereGLTest.cpp DisplayTransformGLTest.cpp
    DEPS nacre::render nacre::shading nacre_test_support)
