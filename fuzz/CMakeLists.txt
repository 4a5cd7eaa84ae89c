# libFuzzer targets over every loader that reads a user's bytes (docs/reliability.md). Configured only
# by scripts/fuzz.sh (NACRE_FUZZ=ON, clang-14): the top-level CMakeLists then builds every library
# with -fsanitize=fuzzer-no-link,address,undefined, and these mains link libFuzzer.
function(nacre_add_fuzzer name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;DEFINITIONS" ${ARGN})
    add_executable(fuzz-${name} ${ARG_SOURCES})
    target_include_directories(fuzz-${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(fuzz-${name} PRIVATE ${ARG_DEFINITIONS})
    target_link_libraries(fuzz-${name} PRIVATE ${ARG_DEPS} nacre_warnings)
    target_link_options(fuzz-${name} PRIVATE -fsanitize=fuzzer)
endfunction()

nacre_add_fuzzer(gltf SOURCES GltfFuzzer.cpp DEPS nacre::scene DEFINITIONS NACRE_FUZZ_EXTENSION=".gltf")
nacre_add_fuzzer(glb SOURCES GltfFuzzer.cpp DEPS nacre::scene DEFINITIONS NACRE_FUZZ_EXTENSION=".glb")
nacre_add_fuzzer(image SOURCES ImageFuzzer.cpp DEPS nacre::scene nacre_tinygltf OpenImageIO::OpenImageIO)
nacre_add_fuzzer(environment SOURCES EnvironmentFuzzer.cpp DEPS nacre::environment)
nacre_add_fuzzer(script SOURCES ScriptFuzzer.cpp ${PROJECT_SOURCE_DIR}/apps/view/Script.cpp)
target_include_directories(fuzz-script PRIVATE ${PROJECT_SOURCE_DIR}/apps)
nacre_add_fuzzer(draco SOURCES DracoFuzzer.cpp DEPS nacre_draco)
target_include_directories(fuzz-draco PRIVATE ${PROJECT_SOURCE_DIR}/engine)
