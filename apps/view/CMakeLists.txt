# nacre-view: the windowed viewer (docs/viewer.md). Needs GLFW (libglfw3-dev) and Dear ImGui
# (Debian's libimgui-dev: a static library with the GLFW and OpenGL 3 backends inside). The GLFW
# window (engine/gl/Window.cpp) is built here, so that the headless engine never links GLFW.
find_package(PkgConfig)
if(PkgConfig_FOUND)
    pkg_check_modules(GLFW3 IMPORTED_TARGET glfw3)
    pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
endif()
if(NOT GLFW3_FOUND OR NOT IMGUI_FOUND)
    message(STATUS "nacre-view off: needs glfw3 and imgui (libglfw3-dev, libimgui-dev; scripts/install-deps.sh)")
    return()
endif()

add_library(nacre_window STATIC ${PROJECT_SOURCE_DIR}/engine/gl/Window.cpp)
target_link_libraries(nacre_window PUBLIC nacre::gl PRIVATE PkgConfig::GLFW3 nacre_warnings)

add_executable(nacre-view main.cpp Viewer.cpp Input.cpp Panel.cpp ScriptPlayer.cpp Script.cpp ShaderWatcher.cpp
    LightEdits.cpp Presenter.cpp ChannelViewPass.cpp ChannelView.cpp ViewOptions.cpp OrbitCamera.cpp
    AnimationPlayer.cpp)
target_include_directories(nacre-view PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
# imgui's headers are a system's: its warnings are not ours.
pkg_get_variable(IMGUI_INCLUDEDIR imgui includedir)
target_include_directories(nacre-view SYSTEM PRIVATE ${IMGUI_INCLUDE_DIRS} ${IMGUI_INCLUDEDIR}/backends)
target_link_libraries(nacre-view PRIVATE nacre_app_common nacre_window PkgConfig::GLFW3 ${IMGUI_LINK_LIBRARIES}
    ${CMAKE_DL_LIBS} nacre_warnings)
add_dependencies(nacre-view nacre-shaders)
