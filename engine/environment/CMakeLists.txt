# Environment lighting, CPU side: equirectangular maps (load, sanitize, direction convention), their
# SH projection and brute-force irradiance, GGX prefiltering references, the preprocessing cache.
nacre_add_library(environment
    SOURCES EnvironmentMap.cpp ShProjection.cpp PreprocessCache.cpp Prefilter.cpp SpecularSh.cpp
    DEPS nacre::math nacre::shading glm::glm
    PRIVATE_DEPS nacre::image)
