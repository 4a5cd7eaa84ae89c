# What the apps share: command-line options common to nacre-shot and the viewer, loading a scene
# file into a renderable state, and the JSON frame report.
add_library(nacre_app_common STATIC Options.cpp SceneLoading.cpp FrameReport.cpp ScenePick.cpp ExitStatus.cpp
    RotatedSquare.cpp)
target_include_directories(nacre_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(nacre_app_common PUBLIC nacre::render nacre::scene nacre::geometry nacre::image nacre::environment nacre::spatial
    PRIVATE nacre_warnings)
