nacre_add_gtest(NAME geometry_tests
    SOURCES
        FlatNormalsTest.cpp
        SmoothNormalsTest.cpp
        TangentsTest.cpp
        SanitizeTest.cpp
        PrepareForRenderingTest.cpp
        SubdivisionTest.cpp
        DisplacementTest.cpp
        PerlinTest.cpp
    DEPS nacre::geometry nacre::scene)
