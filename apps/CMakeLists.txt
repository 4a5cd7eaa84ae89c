# Thin mains over the engine: parse options, call the engine, print.
add_subdirectory(common)
foreach(app shot view bench envgen)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${app}/CMakeLists.txt)
        add_subdirectory(${app})
    endif()
endforeach()
