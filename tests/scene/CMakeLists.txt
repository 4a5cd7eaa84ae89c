# The glTF loader's tests write the small glTF files they need themselves (tests/scene/GltfWriter.h).
find_package(nlohmann_json REQUIRED)
find_package(meshoptimizer REQUIRED CONFIG) # MeshoptTest compresses its meshes with the encoder

nacre_add_gtest(NAME scene_tests
    SOURCES
        GltfWriter.cpp
        AccessorTest.cpp
        CameraLightTest.cpp
        HierarchyTest.cpp
        MaterialTest.cpp
        SampleModelsTest.cpp
        UriConfinementTest.cpp
        ValidationTest.cpp
        DisplacementExtensionTest.cpp
        DracoTest.cpp
        MeshoptTest.cpp
        SpecularGlossinessTest.cpp
        PrintableMessageTest.cpp
        AnimationTest.cpp
        SkinTest.cpp
        FuzzRegressionTest.cpp
    DEPS nacre::scene nacre::shading nacre_test_names nacre_tinygltf nlohmann_json::nlohmann_json nacre_draco meshoptimizer::meshoptimizer)
