nacre_add_library(render
    SOURCES
        CameraView.cpp
        FrameSettings.cpp
        LightData.cpp
        GpuScene.cpp
        GBuffer.cpp
        Renderer.cpp
        ForwardPass.cpp
        LightVolumes.cpp
        GpuEnvironment.cpp
        CullingOverlay.cpp
    DEPS nacre::gl nacre::math nacre::scene nacre::spatial nacre::environment nacre::shading glm::glm)
