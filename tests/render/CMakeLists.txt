nacre_add_gtest(NAME render_tests GL SOURCES AnalyticSphereGLTest.cpp
    DEPS nacre::render nacre::shading nacre_test_support)
