#include "scene/MaterialVariants.h"

#include "gltf/PrintableMessage.h"
#include "scene/Gltf.h"

#include <charconv>

namespace nacre::scene {

int findMaterialVariant(const Scene& scene, const std::string& nameOrIndex) {
    for (std::size_t v = 0; v < scene.materialVariants.size(); ++v)
        if (scene.materialVariants[v] == nameOrIndex) return static_cast<int>(v);
    int index = -1;
    const auto [end, error] =
        std::from_chars(nameOrIndex.data(), nameOrIndex.data() + nameOrIndex.size(), index);
    if (error == std::errc() && end == nameOrIndex.data() + nameOrIndex.size() && index >= 0 &&
        static_cast<std::size_t>(index) < scene.materialVariants.size())
        return index;
    std::string names;
    for (const std::string& name : scene.materialVariants) names += (names.empty() ? "" : ", ") + name;
    throw LoadError(gltf::printableMessage(
        scene.sourcePath + ": no material variant '" + nameOrIndex + "' (" +
        (names.empty() ? std::string("the file has no KHR_materials_variants") : "variants: " + names) +
        ")"));
}

void selectMaterialVariant(Scene& scene, std::optional<int> variant) {
    for (Mesh& mesh : scene.meshes)
        for (Primitive& primitive : mesh.primitives) {
            primitive.material = primitive.defaultMaterial;
            if (!variant) continue;
            for (const auto& [v, material] : primitive.variantMaterials)
                if (v == *variant) primitive.material = material;
        }
}

} // namespace nacre::scene
