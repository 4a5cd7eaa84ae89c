#include "render/MaterialBlock.h"

#include <cmath>

namespace nacre::render {

std::array<const scene::TextureRef*, shading::MATERIAL_MAP_COUNT>
materialMaps(const scene::Material& material) {
    return {&material.baseColorTexture,
            &material.metallicRoughnessTexture,
            &material.normalTexture,
            &material.occlusionTexture,
            &material.emissiveTexture,
            &material.specularTexture,
            &material.specularColorTexture,
            &material.clearcoatTexture,
            &material.clearcoatRoughnessTexture,
            &material.clearcoatNormalTexture,
            &material.sheenColorTexture,
            &material.sheenRoughnessTexture,
            &material.anisotropyTexture,
            &material.iridescenceTexture,
            &material.iridescenceThicknessTexture};
}

MaterialBlock makeMaterialBlock(const scene::Material& material) {
    MaterialBlock block;
    block.baseColorFactor = material.baseColorFactor;
    block.metallicFactor = material.metallicFactor;
    block.roughnessFactor = material.roughnessFactor;
    block.normalScale = material.normalScale;
    block.occlusionStrength = material.occlusionStrength;
    block.emission = material.emission();
    block.alphaCutoff = material.alphaCutoff;
    // F0 of a dielectric from its index of refraction (KHR_materials_ior): ((n - 1) / (n + 1))^2.
    const float iorRatio = (material.ior - 1.0f) / (material.ior + 1.0f);
    block.iorF0 = iorRatio * iorRatio;
    block.specularColorFactor = material.specularColorFactor;
    block.specularWeight = material.specularFactor;
    block.clearcoat = material.clearcoatFactor;
    block.clearcoatRoughness = material.clearcoatRoughnessFactor;
    block.clearcoatNormalScale = material.clearcoatNormalScale;
    block.sheenColor = material.sheenColorFactor;
    block.sheenRoughness = material.sheenRoughnessFactor;
    block.iridescence = glm::vec4(material.iridescenceFactor, material.iridescenceIor,
                                  material.iridescenceThicknessMinimum, material.iridescenceThicknessMaximum);
    block.anisotropy = glm::vec4(material.anisotropyStrength, std::cos(material.anisotropyRotation),
                                 std::sin(material.anisotropyRotation), 0.0f);
    const auto maps = materialMaps(material);
    for (int slot = 0; slot < shading::MATERIAL_MAP_COUNT; ++slot) {
        const scene::TextureRef& ref = *maps[static_cast<std::size_t>(slot)];
        block.texCoord[slot].x = ref.effectiveTexCoord();
        const glm::mat3 uv = ref.transform ? ref.transform->matrix() : glm::mat3(1.0f);
        for (int column = 0; column < 3; ++column)
            block.uvTransform[slot][column] = glm::vec4(uv[column], 0.0f);
    }
    return block;
}

} // namespace nacre::render
