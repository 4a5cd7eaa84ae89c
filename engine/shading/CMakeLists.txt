nacre_add_library(shading
    SOURCES
        Brdf.cpp
        BrdfTerms.cpp
        ColorSpace.cpp
        GBufferPacking.cpp
        Lights.cpp
        NormalEncoding.cpp
        Tonemap.cpp
        Vectors.cpp
        ShIrradiance.cpp
        Ibl.cpp
        Clearcoat.cpp
        Sheen.cpp
        SheenAlbedo.cpp
        Anisotropy.cpp
        Iridescence.cpp
    DEPS nacre::math glm::glm)
