add_executable(nacre-shot main.cpp)
target_link_libraries(nacre-shot PRIVATE nacre_app_common nacre_warnings)
add_dependencies(nacre-shot nacre-shaders)
