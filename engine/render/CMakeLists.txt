nacre_add_library(render
    SOURCES
        CameraView.cpp
        LightData.cpp
        GpuScene.cpp
        GBuffer.cpp
        Renderer.cpp
    DEPS nacre::gl nacre::math nacre::scene nacre::spatial glm::glm)
