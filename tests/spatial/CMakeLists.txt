nacre_add_gtest(NAME spatial_tests
    SOURCES
        CullTest.cpp
        RefitTest.cpp
        TriangleTest.cpp
        RayTest.cpp
        SahTest.cpp
        PixelRayTest.cpp
    DEPS nacre::spatial)
