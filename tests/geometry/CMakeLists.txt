nacre_add_gtest(NAME geometry_tests
    SOURCES
        FlatNormalsTest.cpp
        SmoothNormalsTest.cpp
        TangentsTest.cpp
        SanitizeTest.cpp
        PrepareForRenderingTest.cpp
    DEPS nacre::geometry nacre::scene)
