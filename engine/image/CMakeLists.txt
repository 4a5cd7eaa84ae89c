# Image files and image comparison. OpenImageIO stays private: the public headers only speak
# nacre::image::ImageF, so consumers never compile against OIIO.
nacre_add_library(image
    SOURCES ImageIO.cpp ExrHeaderCheck.cpp AtomicFile.cpp Compare.cpp FiniteStats.cpp Crop.cpp
    DEPS glm::glm
    PRIVATE_DEPS OpenImageIO::OpenImageIO)
