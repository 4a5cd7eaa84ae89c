nacre_add_gtest(NAME gl_tests GL SOURCES ContextGLTest.cpp ProgramGLTest.cpp ShaderSourceTest.cpp
    DEPS nacre::gl nacre_test_support)
