add_executable(nacre-envgen main.cpp Report.cpp)
target_link_libraries(nacre-envgen PRIVATE nacre::environment nacre::shading nacre::math nacre::render nacre::gl
    nacre_warnings)
target_include_directories(nacre-envgen PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(nacre-envgen nacre-shaders)
