nacre_add_library(spatial
    SOURCES
        Bvh.cpp
        ObjectBvh.cpp
        TriangleBvh.cpp
        RayScene.cpp
        PixelRay.cpp
    DEPS nacre::math glm::glm)
