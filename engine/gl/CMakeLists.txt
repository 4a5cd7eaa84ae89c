# The GL loader (glad, generated and committed; see glad/README.md).
add_library(nacre_glad STATIC glad/src/gl.c)
target_include_directories(nacre_glad SYSTEM PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/glad/include)
set_target_properties(nacre_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

nacre_add_library(gl
    SOURCES
        Context.cpp
        EglContext.cpp
        OsmesaContext.cpp
        DebugOutput.cpp
        Objects.cpp
        Program.cpp
        ShaderSource.cpp
        GpuTimer.cpp
    DEPS nacre_glad
    PRIVATE_DEPS OpenGL::EGL PkgConfig::OSMESA ${CMAKE_DL_LIBS})
target_compile_definitions(nacre_gl PUBLIC NACRE_SHADER_SOURCE_DIR="${CMAKE_SOURCE_DIR}/shaders")
