# nacre_scene: the CPU scene model (Scene.h) and the glTF 2.0 loader (Gltf.h).
# nlohmann-json is header only: the loader pre-checks the raw JSON with it (GLB container, uris,
# buffer views, required extensions) before tinygltf reads a single external file.
find_package(nlohmann_json REQUIRED)
# KHR_draco_mesh_compression: Debian's libdraco-dev (the Draco project's decoder), in a shared library
# of its own that links the static libdraco.a and exports only DracoMesh: Debian's libdraco.so also
# exports the tinygltf and stb_image copies Draco's tools bundle, which would interpose on Debian's
# libtinygltf in any program linking both (gltf/DracoMesh.h says what that broke).
find_package(draco REQUIRED CONFIG)
# EXT_meshopt_compression: Debian's libmeshoptimizer-dev (its exports are meshopt_* only).
find_package(meshoptimizer REQUIRED CONFIG)
add_library(nacre_draco SHARED gltf/DracoMesh.cpp)
set_target_properties(nacre_draco PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(nacre_draco PRIVATE nacre_warnings draco::draco_static)
target_link_options(nacre_draco PRIVATE "LINKER:--exclude-libs,ALL")

nacre_add_library(scene
    SOURCES
        Animation.cpp
        MaterialVariants.cpp
        Flatten.cpp
        Node.cpp
        PosedBounds.cpp
        TextureTransform.cpp
        Gltf.cpp
        SpecularGlossiness.cpp
        gltf/AccessorReader.cpp
        gltf/AnimationConverter.cpp
        gltf/DocumentPrecheck.cpp
        gltf/DracoDecoder.cpp
        gltf/ExtensionValues.cpp
        gltf/GlbContainer.cpp
        gltf/ImageDecoder.cpp
        gltf/InstancingConverter.cpp
        gltf/MaterialConverter.cpp
        gltf/MeshConverter.cpp
        gltf/MeshoptDecoder.cpp
        gltf/NodeConverter.cpp
        gltf/PrintableMessage.cpp
        gltf/SkinConverter.cpp
        gltf/UriConfinement.cpp
    DEPS glm::glm
    PRIVATE_DEPS nacre::math nacre::shading nacre_tinygltf nacre_draco meshoptimizer::meshoptimizer OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
