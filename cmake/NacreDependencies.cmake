# Every dependency comes from Debian 12's packages (scripts/install-deps.sh installs them).
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(glfw3 REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# Debian's OpenImageIO target lists /usr/include/opencv4, which the package does not install:
# drop include folders that do not exist so that consumers compile.
function(nacre_drop_missing_includes target)
    if(NOT TARGET ${target})
        return()
    endif()
    get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
    set(kept "")
    foreach(dir IN LISTS dirs)
        if(EXISTS "${dir}")
            list(APPEND kept "${dir}")
        endif()
    endforeach()
    set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${kept}")
endfunction()
nacre_drop_missing_includes(OpenImageIO::OpenImageIO)
nacre_drop_missing_includes(OpenImageIO::OpenImageIO_Util)

# tinygltf's header includes stb and nlohmann-json from Debian's own folders.
add_library(nacre_tinygltf INTERFACE)
target_link_libraries(nacre_tinygltf INTERFACE TinyGLTF::TinyGLTF)
target_include_directories(nacre_tinygltf SYSTEM INTERFACE /usr/include/stb)

if(NACRE_BUILD_TESTS)
    find_package(GTest REQUIRED)
endif()
if(NACRE_BUILD_BENCH)
    find_package(benchmark REQUIRED)
endif()
