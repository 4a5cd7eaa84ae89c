nacre_add_gtest(NAME math_tests
    SOURCES
        ProjectionTest.cpp
        LookAtTest.cpp
        AabbTest.cpp
        FrustumTest.cpp
        BarycentricTest.cpp
        DoubleTransformTest.cpp
        SphericalHarmonicsTest.cpp
        PolygonCoverageTest.cpp
    DEPS nacre::math)
