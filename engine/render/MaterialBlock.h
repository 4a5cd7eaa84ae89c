#pragma once
// A material as gbuffer.frag reads it: its factors and, per texture slot, the TEXCOORD set and the
// KHR_texture_transform matrix, in the std140 layout of the shader's `Material` block. Built once per
// material at load (GpuScene); a draw only binds it (MATERIAL_BLOCK).

#include "scene/Scene.h"
#include "shading/Constants.h"

#include <array>
#include <glm/glm.hpp>

namespace nacre::render {

struct MaterialBlock {
    glm::vec4 baseColorFactor{1.0f}; // offset 0
    float metallicFactor = 1.0f, roughnessFactor = 1.0f, normalScale = 1.0f, occlusionStrength = 1.0f; // 16
    glm::vec3 emission{0.0f};                                                                          // 32
    float alphaCutoff = 0.5f;                                                                          // 44
    float iorF0 = 0.04f;                                                                               // 48
    float padding[3] = {};               // a vec3 starts on 16 bytes
    glm::vec3 specularColorFactor{1.0f}; // 64
    float specularWeight = 1.0f;         // 76
    float clearcoat = 0.0f, clearcoatRoughness = 0.0f,
          clearcoatNormalScale = 1.0f;                          // 80: KHR_materials_clearcoat
    float padding2 = 0.0f;                                      // 92
    glm::vec3 sheenColor{0.0f};                                 // 96: KHR_materials_sheen
    float sheenRoughness = 0.0f;                                // 108
    glm::vec4 anisotropy{0.0f, 1.0f, 0.0f, 0.0f};               // 112: strength, cos and sin of the rotation
    glm::vec4 iridescence{0.0f, 1.3f, 100.0f, 400.0f};          // 128: factor, ior, thickness min, max
    glm::ivec4 texCoord[shading::MATERIAL_MAP_COUNT] = {};      // 144: std140 int[] strides 16
    glm::vec4 uvTransform[shading::MATERIAL_MAP_COUNT][3] = {}; // 384: mat3 columns as vec4
};
static_assert(sizeof(MaterialBlock) == 1104, "MaterialBlock must match gbuffer.frag's std140 Material block");

// The texture unit of each material slot (MATERIAL_*_UNIT): the clearcoat and sheen maps' units are
// not contiguous with the others' (constants.glsl).
inline constexpr int MATERIAL_UNITS[shading::MATERIAL_MAP_COUNT] = {
    shading::MATERIAL_BASE_COLOR_UNIT,
    shading::MATERIAL_METAL_ROUGH_UNIT,
    shading::MATERIAL_NORMAL_UNIT,
    shading::MATERIAL_OCCLUSION_UNIT,
    shading::MATERIAL_EMISSIVE_UNIT,
    shading::MATERIAL_SPECULAR_UNIT,
    shading::MATERIAL_SPECULAR_COLOR_UNIT,
    shading::MATERIAL_CLEARCOAT_UNIT,
    shading::MATERIAL_CLEARCOAT_ROUGHNESS_UNIT,
    shading::MATERIAL_CLEARCOAT_NORMAL_UNIT,
    shading::MATERIAL_SHEEN_COLOR_UNIT,
    shading::MATERIAL_SHEEN_ROUGHNESS_UNIT,
    shading::MATERIAL_ANISOTROPY_UNIT,
    shading::MATERIAL_IRIDESCENCE_UNIT,
    shading::MATERIAL_IRIDESCENCE_THICKNESS_UNIT};

// The block of a material (its texture slots in MATERIAL_*_UNIT order).
MaterialBlock makeMaterialBlock(const scene::Material& material);

// The texture references of a material, in MATERIAL_*_UNIT order.
std::array<const scene::TextureRef*, shading::MATERIAL_MAP_COUNT>
materialMaps(const scene::Material& material);

} // namespace nacre::render
