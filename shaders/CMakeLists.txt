# Shaders are validated by glslang at build time, before any GL context exists: every program in
# Programs.cmake, with no feature and with all of them, as the engine assembles it.
add_executable(nacre-shader-flatten tools/flatten.cpp)
target_link_libraries(nacre-shader-flatten PRIVATE nacre::gl nacre_warnings)

file(GLOB_RECURSE NACRE_SHADER_FILES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/*.comp ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
set(validate_args
    -DFLATTEN=$<TARGET_FILE:nacre-shader-flatten>
    -DVALIDATOR=${GLSLANG_VALIDATOR}
    -DROOT=${CMAKE_CURRENT_SOURCE_DIR}
    -DOUT=${CMAKE_BINARY_DIR}/shaders-flat)
set(stamp ${CMAKE_BINARY_DIR}/shaders-flat/validated.stamp)
add_custom_command(OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} ${validate_args} -DSTAMP=${stamp} -P ${CMAKE_CURRENT_SOURCE_DIR}/ValidateShaders.cmake
    DEPENDS ${NACRE_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/ValidateShaders.cmake
        ${CMAKE_CURRENT_SOURCE_DIR}/Programs.cmake nacre-shader-flatten
    COMMENT "Validating shaders with glslang")
add_custom_target(nacre-shaders ALL DEPENDS ${stamp})

add_test(NAME shaders.glslang
    COMMAND ${CMAKE_COMMAND} ${validate_args} -DOUT=${CMAKE_BINARY_DIR}/shaders-flat-test
        -P ${CMAKE_CURRENT_SOURCE_DIR}/ValidateShaders.cmake)
set_tests_properties(shaders.glslang PROPERTIES LABELS cpu)
