nacre_add_library(shading
    SOURCES
        Brdf.cpp
        BrdfTerms.cpp
        ColorSpace.cpp
        Lights.cpp
        NormalEncoding.cpp
        Tonemap.cpp
    DEPS nacre::math glm::glm)
