nacre_add_gtest(NAME shading_tests
    SOURCES
        BrdfTest.cpp
        ClearcoatTest.cpp
        SheenTest.cpp
        AnisotropyTest.cpp
        IridescenceTest.cpp
        WhiteFurnaceTest.cpp
        LightsTest.cpp
        LightRadiusTest.cpp
        TonemapTest.cpp
        NormalEncodingTest.cpp
        GBufferPackingTest.cpp
        VectorsTest.cpp
        SpecularAntialiasingTest.cpp
    DEPS nacre::shading)

# The GLSL twins compile: every shaders/include file Nacre's shading owns is assembled the way the
# engine's loader does it (textual #include, NACRE_CONSTANT defined) into a fragment shader that calls
# every function, and glslangValidator checks it as OpenGL GLSL 4.50.
nacre_add_gtest(NAME shading_glsl_tests
    SOURCES GlslIncludesTest.cpp
    DEPS nacre::shading nacre::gl)
target_compile_definitions(shading_glsl_tests PRIVATE GLSLANG_VALIDATOR="${GLSLANG_VALIDATOR}")
