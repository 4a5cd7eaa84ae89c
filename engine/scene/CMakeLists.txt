# nacre_scene: the CPU scene model (Scene.h) and the glTF 2.0 loader (Gltf.h).
# nlohmann-json is header only: the loader pre-checks the raw JSON with it (GLB container, uris,
# buffer views, required extensions) before tinygltf reads a single external file.
find_package(nlohmann_json REQUIRED)

nacre_add_library(scene
    SOURCES
        Flatten.cpp
        TextureTransform.cpp
        Gltf.cpp
        gltf/AccessorReader.cpp
        gltf/DocumentPrecheck.cpp
        gltf/ExtensionValues.cpp
        gltf/GlbContainer.cpp
        gltf/ImageDecoder.cpp
        gltf/MaterialConverter.cpp
        gltf/MeshConverter.cpp
        gltf/NodeConverter.cpp
        gltf/UriConfinement.cpp
    DEPS glm::glm
    PRIVATE_DEPS nacre_tinygltf OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
