nacre_add_library(math
    SOURCES
        Projection.cpp
        LookAt.cpp
        Aabb.cpp
        Frustum.cpp
        Barycentric.cpp
        DoubleTransform.cpp
        SphericalHarmonics.cpp
        PolygonCoverage.cpp
    DEPS glm::glm)
