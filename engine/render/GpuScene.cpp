#include "render/GpuScene.h"

#include "render/MaterialBlock.h"
#include "render/MetallicRoughnessInAlpha.h"
#include "render/ProgramVariants.h"
#include "render/UnitNormalTexels.h"
#include "shading/SheenAlbedo.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace nacre::render {
namespace {

template <typename T> gl::Buffer uploadArray(const std::vector<T>& values, std::size_t& bytes) {
    bytes += values.size() * sizeof(T);
    return gl::Buffer::fromSpan(std::span<const T>(values));
}

// Attribute locations of gbuffer.vert.
enum AttributeLocation : GLuint {
    POSITION = 0,
    NORMAL = 1,
    TANGENT = 2,
    UV0 = 3,
    UV1 = 4,
    COLOR0 = 5,
    JOINTS0 = 6,
    WEIGHTS0 = 7, // JOINTS_1 and WEIGHTS_1 follow at 8 and 9
};

void attach(GpuPrimitive& gpu, AttributeLocation location, gl::Buffer buffer, GLint components,
            GLsizei stride) {
    const GLuint binding = location;
    glVertexArrayVertexBuffer(gpu.vertexArray.name(), binding, buffer.name(), 0, stride);
    glVertexArrayAttribFormat(gpu.vertexArray.name(), location, components, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(gpu.vertexArray.name(), location, binding);
    glEnableVertexArrayAttrib(gpu.vertexArray.name(), location);
    gpu.buffers.push_back(std::move(buffer));
}

// JOINTS_n as four unsigned shorts, read by the shader as integers (uvec4).
void attachJoints(GpuPrimitive& gpu, GLuint location, gl::Buffer buffer) {
    glVertexArrayVertexBuffer(gpu.vertexArray.name(), location, buffer.name(), 0, sizeof(glm::u16vec4));
    glVertexArrayAttribIFormat(gpu.vertexArray.name(), location, 4, GL_UNSIGNED_SHORT, 0);
    glVertexArrayAttribBinding(gpu.vertexArray.name(), location, location);
    glEnableVertexArrayAttrib(gpu.vertexArray.name(), location);
    gpu.buffers.push_back(std::move(buffer));
}

// The influences as gbuffer.vert reads them: per vertex, the same joint's weights merged, zero weights
// dropped, the rest sorted greatest first over both sets (the shader stops at the first zero weight,
// so a vertex pays one matrix fetch per joint that moves it). The second set is uploaded only where
// some vertex has more than four joints.
std::vector<scene::SkinInfluences> canonicalInfluences(const std::vector<scene::SkinInfluences>& sets) {
    if (sets.empty()) return {};
    const std::size_t vertices = sets[0].joints.size();
    std::vector<scene::SkinInfluences> out(scene::MAX_INFLUENCE_SETS);
    for (auto& set : out) {
        set.joints.assign(vertices, glm::u16vec4(0));
        set.weights.assign(vertices, glm::vec4(0.0f));
    }
    bool secondSetUsed = false;
    for (std::size_t v = 0; v < vertices; ++v) {
        std::array<std::pair<float, std::uint16_t>, 4 * scene::MAX_INFLUENCE_SETS> pairs{};
        std::size_t count = 0;
        for (const auto& set : sets)
            for (int i = 0; i < 4; ++i) {
                const float w = set.weights[v][i];
                if (w <= 0.0f) continue;
                const std::uint16_t joint = set.joints[v][i];
                const auto used = pairs.begin() + static_cast<std::ptrdiff_t>(count);
                const auto same =
                    std::find_if(pairs.begin(), used, [&](const auto& p) { return p.second == joint; });
                if (same != used)
                    same->first += w;
                else
                    pairs[count++] = {w, joint};
            }
        // Insertion sort, greatest weight first: at most 8 entries.
        for (std::size_t k = 1; k < count; ++k)
            for (std::size_t m = k; m > 0 && pairs[m - 1].first < pairs[m].first; --m)
                std::swap(pairs[m - 1], pairs[m]);
        for (std::size_t k = 0; k < count; ++k) {
            out[k / 4].joints[v][static_cast<int>(k % 4)] = pairs[k].second;
            out[k / 4].weights[v][static_cast<int>(k % 4)] = pairs[k].first;
        }
        secondSetUsed = secondSetUsed || count > 4;
    }
    if (!secondSetUsed) out.resize(1);
    return out;
}

// The morph displacements as GpuMorphTargets lays them out; a target that does not move an attribute
// some other target moves contributes zeros there.
GpuMorphTargets uploadMorphTargets(const scene::Primitive& primitive, std::size_t& bytes) {
    GpuMorphTargets morph;
    if (primitive.targets.empty()) return morph;
    bool normals = false, tangents = false;
    for (const auto& target : primitive.targets) {
        normals = normals || !target.normals.empty();
        tangents = tangents || (!target.tangents.empty() && !primitive.tangents.empty());
    }
    morph.targets = static_cast<int>(primitive.targets.size());
    morph.vertexCount = static_cast<int>(primitive.positions.size());
    morph.normalTexel = normals ? morph.texels++ : -1;
    morph.tangentTexel = tangents ? morph.texels++ : -1;
    GLint maxTexels = 0;
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
    const std::size_t texelCount =
        primitive.targets.size() * primitive.positions.size() * static_cast<std::size_t>(morph.texels);
    if (texelCount > static_cast<std::size_t>(maxTexels))
        throw std::runtime_error("a primitive's morph targets need " + std::to_string(texelCount) +
                                 " texels, more than this GL's buffer textures hold (" +
                                 std::to_string(maxTexels) + ")");
    std::vector<glm::vec3> texels(texelCount, glm::vec3(0.0f));
    const auto vertices = primitive.positions.size();
    const auto stride = static_cast<std::size_t>(morph.texels);
    for (std::size_t t = 0; t < primitive.targets.size(); ++t) {
        const scene::MorphTarget& target = primitive.targets[t];
        for (std::size_t v = 0; v < vertices; ++v) {
            glm::vec3* out = &texels[(t * vertices + v) * stride];
            if (!target.positions.empty()) out[0] = target.positions[v];
            if (morph.normalTexel >= 0 && !target.normals.empty()) out[morph.normalTexel] = target.normals[v];
            if (morph.tangentTexel >= 0 && !target.tangents.empty())
                out[morph.tangentTexel] = target.tangents[v];
        }
    }
    morph.buffer = uploadArray(texels, bytes);
    morph.deltas = gl::Texture::createBuffer(GL_RGB32F, morph.buffer.name());
    return morph;
}

GpuPrimitive uploadPrimitive(const scene::Primitive& primitive, std::size_t& bytes) {
    GpuPrimitive gpu;
    gpu.vertexArray = gl::VertexArray::create();
    gpu.material = primitive.material;
    attach(gpu, POSITION, uploadArray(primitive.positions, bytes), 3, sizeof(glm::vec3));
    // Lines and points may have no normals (then unlit): the attribute stays disabled.
    if (!primitive.normals.empty())
        attach(gpu, NORMAL, uploadArray(primitive.normals, bytes), 3, sizeof(glm::vec3));
    gpu.drawMode = primitive.topology == scene::Topology::Lines    ? GL_LINES
                   : primitive.topology == scene::Topology::Points ? GL_POINTS
                                                                   : GL_TRIANGLES;
    gpu.unlit = primitive.unlit();
    if (!primitive.tangents.empty()) {
        attach(gpu, TANGENT, uploadArray(primitive.tangents, bytes), 4, sizeof(glm::vec4));
        gpu.vertexFeatures |= VERTEX_TANGENTS;
    }
    if (primitive.texCoords.size() > 0 && !primitive.texCoords[0].empty()) {
        attach(gpu, UV0, uploadArray(primitive.texCoords[0], bytes), 2, sizeof(glm::vec2));
        gpu.vertexFeatures |= VERTEX_UV0;
    }
    if (primitive.texCoords.size() > 1 && !primitive.texCoords[1].empty()) {
        attach(gpu, UV1, uploadArray(primitive.texCoords[1], bytes), 2, sizeof(glm::vec2));
        gpu.vertexFeatures |= VERTEX_UV1;
    }
    if (!primitive.colors.empty()) {
        attach(gpu, COLOR0, uploadArray(primitive.colors, bytes), 4, sizeof(glm::vec4));
        gpu.vertexFeatures |= VERTEX_COLOR0;
    }
    const std::vector<scene::SkinInfluences> influences = canonicalInfluences(primitive.influences);
    for (std::size_t set = 0; set < influences.size(); ++set) {
        const auto location = static_cast<GLuint>(JOINTS0 + 2 * set);
        attachJoints(gpu, location, uploadArray(influences[set].joints, bytes));
        attach(gpu, static_cast<AttributeLocation>(location + 1), uploadArray(influences[set].weights, bytes),
               4, sizeof(glm::vec4));
        gpu.influenceSets = static_cast<int>(set + 1);
    }
    gpu.morph = uploadMorphTargets(primitive, bytes);
    if (!primitive.indices.empty()) {
        gpu.indexBuffer = uploadArray(primitive.indices, bytes);
        glVertexArrayElementBuffer(gpu.vertexArray.name(), gpu.indexBuffer.name());
        gpu.indexed = true;
        gpu.elementCount = static_cast<GLsizei>(primitive.indices.size());
    } else {
        const std::size_t perElement = gpu.drawMode == GL_TRIANGLES ? 3 : gpu.drawMode == GL_LINES ? 2 : 1;
        gpu.elementCount =
            static_cast<GLsizei>(primitive.positions.size() - primitive.positions.size() % perElement);
    }
    return gpu;
}

gl::Sampler makeSampler(const scene::Sampler& description, float maxAnisotropy) {
    gl::Sampler sampler = gl::Sampler::create();
    glSamplerParameteri(sampler.name(), GL_TEXTURE_MAG_FILTER, description.magFilter);
    glSamplerParameteri(sampler.name(), GL_TEXTURE_MIN_FILTER, description.minFilter);
    glSamplerParameteri(sampler.name(), GL_TEXTURE_WRAP_S, description.wrapS);
    glSamplerParameteri(sampler.name(), GL_TEXTURE_WRAP_T, description.wrapT);
    // Anisotropic filtering where the sampler filters trilinearly, clamped to what the driver offers.
    if (maxAnisotropy > 1.0f && description.minFilter == GL_LINEAR_MIPMAP_LINEAR &&
        (GLAD_GL_EXT_texture_filter_anisotropic || GLAD_GL_ARB_texture_filter_anisotropic)) {
        float driverMax = 1.0f;
        glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, &driverMax);
        glSamplerParameterf(sampler.name(), GL_TEXTURE_MAX_ANISOTROPY_EXT,
                            std::min(maxAnisotropy, driverMax));
    }
    return sampler;
}

// An unlit material's (KHR_materials_unlit) features: its base color map and vertex colors, its alpha
// mode and sides, and the two targets its zero-reflectance surface and emitted color need.
VariantBits unlitVariant(const scene::Material& material, bool baseColorMap, std::uint32_t vertex,
                         const SceneFeatures& features) {
    const int uvSet = material.baseColorTexture.effectiveTexCoord();
    const std::pair<bool, VariantBits> bits[] = {
        {baseColorMap && uvSet == 0 && (vertex & VERTEX_UV0), variantBit("gbuffer", "HAS_UV0")},
        {baseColorMap && uvSet == 1 && (vertex & VERTEX_UV1), variantBit("gbuffer", "HAS_UV1")},
        {baseColorMap && material.baseColorTexture.transform.has_value(),
         variantBit("gbuffer", "HAS_UV_TRANSFORM")},
        {(vertex & VERTEX_COLOR0) != 0, variantBit("gbuffer", "HAS_COLOR0")},
        {baseColorMap, variantBit("gbuffer", "BASECOLOR_MAP")},
        {material.alphaMode == scene::AlphaMode::Mask, variantBit("gbuffer", "ALPHA_MASK")},
        {material.doubleSided, variantBit("gbuffer", "DOUBLE_SIDED")},
        {true, variantBit("gbuffer", "WRITE_SPECULAR")},
        {true, variantBit("gbuffer", "WRITE_EMISSION")},
        {true, variantBit("gbuffer", "UNLIT_MATERIAL")},
        {features.coatTarget, variantBit("gbuffer", "WRITE_COAT")},               // no coat: factor 0 written
        {features.sheenTarget, variantBit("gbuffer", "WRITE_SHEEN")},             // no sheen: color 0 written
        {features.anisotropyTarget, variantBit("gbuffer", "WRITE_ANISOTROPY")},   // strength 0 written
        {features.iridescenceTarget, variantBit("gbuffer", "WRITE_IRIDESCENCE")}, // factor 0 written
    };
    VariantBits variant = 0;
    for (const auto& [on, bit] : bits)
        if (on) variant |= bit;
    return variant;
}

// The G-buffer program's features of a primitive drawn with this material in this scene. Texture
// coordinates and tangents are interpolated only where a sampled map needs them (a varying costs its
// interpolation at every fragment), and KHR_texture_transform only where a sampled map has one (the
// identity's matrix product per map and fragment cost DamagedHelmet's G-buffer pass 4.5 ms).
VariantBits primitiveVariant(const GpuPrimitive& primitive, const scene::Material& material,
                             const MaterialTextures& textures, const SceneFeatures& features) {
    const std::uint32_t vertex = primitive.vertexFeatures;
    const bool hasUv = (vertex & VERTEX_UV0) || (vertex & VERTEX_UV1);
    if (material.unlit) return unlitVariant(material, hasUv && textures.baseColor, vertex, features);
    const bool baseColorMap = hasUv && textures.baseColor;
    const bool metalRoughMap = hasUv && textures.metallicRoughness;
    // The constructor packs a material's maps only where each of its primitives samples both carriers.
    const bool metalRoughInAlpha = textures.metallicRoughnessInAlpha && baseColorMap && hasUv &&
                                   textures.normal && (vertex & VERTEX_TANGENTS);
    const bool normalMap = hasUv && textures.normal && (vertex & VERTEX_TANGENTS);
    const bool occlusionMap = hasUv && textures.occlusion;
    const bool emissiveMap = features.emission && hasUv && textures.emissive;
    const bool specularMap = features.specularTarget && hasUv && textures.specular;
    const bool specularColorMap = features.specularTarget && hasUv && textures.specularColor;
    // KHR_materials_clearcoat: only a coated material samples its maps; every material of a scene with
    // a coat writes the coat target (factor 0 where it has none).
    const bool coated = features.coatTarget && material.hasClearcoat();
    const bool coatMap = coated && hasUv && textures.clearcoat;
    const bool coatRoughnessMap = coated && hasUv && textures.clearcoatRoughness;
    const bool coatNormalMap = coated && hasUv && textures.clearcoatNormal && (vertex & VERTEX_TANGENTS);
    // KHR_materials_sheen: likewise, only a material with sheen samples its maps.
    const bool sheened = features.sheenTarget && material.hasSheen();
    const bool sheenColorMap = sheened && hasUv && textures.sheenColor;
    // The color and roughness are often one RGBA image read at the same coordinates (SheenCloth's):
    // then one sample gives both (the alpha of an sRGB texture is not decoded: it is the linear
    // roughness). A sample saved is a trilinear, anisotropic fetch a fragment on llvmpipe.
    const bool sheenRoughnessInColor = sheenColorMap && textures.sheenRoughnessInColor;
    const bool sheenRoughnessMap = sheened && hasUv && textures.sheenRoughness && !sheenRoughnessInColor;
    // KHR_materials_anisotropy: the direction is the tangent's, rotated; without tangents the material
    // has no direction and writes strength 0 (PrepareForRendering generates them where it can).
    const bool anisotropic =
        features.anisotropyTarget && material.hasAnisotropy() && (vertex & VERTEX_TANGENTS);
    const bool anisotropyMap = anisotropic && hasUv && textures.anisotropy;
    // KHR_materials_iridescence: only a material with a film samples its maps.
    const bool filmed = features.iridescenceTarget && material.hasIridescence();
    const bool iridescenceMap = filmed && hasUv && textures.iridescence;
    const bool iridescenceThicknessMap = filmed && hasUv && textures.iridescenceThickness;
    const bool used[shading::MATERIAL_MAP_COUNT] = {baseColorMap,
                                                    metalRoughMap || metalRoughInAlpha,
                                                    normalMap,
                                                    occlusionMap,
                                                    emissiveMap,
                                                    specularMap,
                                                    specularColorMap,
                                                    coatMap,
                                                    coatRoughnessMap,
                                                    coatNormalMap,
                                                    sheenColorMap,
                                                    sheenRoughnessMap,
                                                    anisotropyMap,
                                                    iridescenceMap,
                                                    iridescenceThicknessMap};
    const auto maps = materialMaps(material);
    bool anyMap = false, anyMapOnUv1 = false, anyTransform = false;
    for (int slot = 0; slot < shading::MATERIAL_MAP_COUNT; ++slot) {
        const scene::TextureRef& ref = *maps[static_cast<std::size_t>(slot)];
        anyMap |= used[slot];
        anyMapOnUv1 |= used[slot] && ref.effectiveTexCoord() == 1;
        anyTransform |= used[slot] && ref.transform.has_value();
    }
    const std::pair<bool, VariantBits> bits[] = {
        {normalMap || coatNormalMap || anisotropic, variantBit("gbuffer", "HAS_TANGENTS")},
        {anyMap && (vertex & VERTEX_UV0), variantBit("gbuffer", "HAS_UV0")},
        {anyMapOnUv1 && (vertex & VERTEX_UV1), variantBit("gbuffer", "HAS_UV1")},
        {anyTransform && anyMap, variantBit("gbuffer", "HAS_UV_TRANSFORM")},
        {(vertex & VERTEX_COLOR0) != 0, variantBit("gbuffer", "HAS_COLOR0")},
        {baseColorMap, variantBit("gbuffer", "BASECOLOR_MAP")},
        {metalRoughMap, variantBit("gbuffer", "METALROUGH_MAP")},
        {metalRoughInAlpha, variantBit("gbuffer", "METALROUGH_IN_ALPHA")},
        {normalMap, variantBit("gbuffer", "NORMAL_MAP")},
        {occlusionMap, variantBit("gbuffer", "OCCLUSION_MAP")},
        {emissiveMap, variantBit("gbuffer", "EMISSIVE_MAP")},
        {material.alphaMode == scene::AlphaMode::Mask, variantBit("gbuffer", "ALPHA_MASK")},
        {material.doubleSided, variantBit("gbuffer", "DOUBLE_SIDED")},
        {features.specularTarget, variantBit("gbuffer", "WRITE_SPECULAR")},
        {specularMap, variantBit("gbuffer", "SPECULAR_MAP")},
        {specularColorMap, variantBit("gbuffer", "SPECULAR_COLOR_MAP")},
        {features.emission, variantBit("gbuffer", "WRITE_EMISSION")},
        {features.coatTarget, variantBit("gbuffer", "WRITE_COAT")},
        {coatMap, variantBit("gbuffer", "COAT_MAP")},
        {coatRoughnessMap, variantBit("gbuffer", "COAT_ROUGHNESS_MAP")},
        {coatNormalMap, variantBit("gbuffer", "COAT_NORMAL_MAP")},
        {features.sheenTarget, variantBit("gbuffer", "WRITE_SHEEN")},
        {sheenColorMap, variantBit("gbuffer", "SHEEN_COLOR_MAP")},
        {sheenRoughnessMap, variantBit("gbuffer", "SHEEN_ROUGHNESS_MAP")},
        {sheenRoughnessInColor, variantBit("gbuffer", "SHEEN_ROUGHNESS_IN_COLOR_MAP")},
        {features.anisotropyTarget, variantBit("gbuffer", "WRITE_ANISOTROPY")},
        {anisotropyMap, variantBit("gbuffer", "ANISOTROPY_MAP")},
        {features.iridescenceTarget, variantBit("gbuffer", "WRITE_IRIDESCENCE")},
        {iridescenceMap, variantBit("gbuffer", "IRIDESCENCE_MAP")},
        {iridescenceThicknessMap, variantBit("gbuffer", "IRIDESCENCE_THICKNESS_MAP")},
    };
    VariantBits variant = 0;
    for (const auto& [on, bit] : bits)
        if (on) variant |= bit;
    return variant;
}

// The drawable as `instance` poses it: its transform, skin matrices and morph weights, whether it
// mirrors, and its box (scene::posedBounds).
void pose(Drawable& drawable, const scene::MeshInstance& instance, const scene::Primitive& primitive) {
    drawable.world = instance.world;
    const bool skinned =
        instance.skin >= 0 && !primitive.influences.empty() && !instance.skinMatrices.empty();
    if (skinned)
        drawable.skinMatrices = instance.skinMatrices;
    else
        drawable.skinMatrices.clear();
    if (!primitive.targets.empty())
        drawable.morphWeights = instance.morphWeights;
    else
        drawable.morphWeights.clear();
    // A skinned vertex ignores the node's transform (glTF 2.0 §3.7.3); its winding follows the joints,
    // judged by the first joint's matrix (a skin whose joints mirror differently has no one answer).
    const glm::dmat4& basis = skinned ? drawable.skinMatrices.front() : instance.world;
    drawable.mirrored = glm::determinant(glm::dmat3(basis)) < 0.0;
    // posedBounds skins and morphs under the same conditions as above (influences and skin matrices;
    // targets and weights): the instance itself is the pose.
    scene::posedBounds(primitive, instance, drawable.jointBoxes, drawable.worldBoundsMin,
                       drawable.worldBoundsMax);
}

} // namespace

PoseUpdate GpuScene::setPose(const scene::FlatScene& flat) {
    using Clock = std::chrono::steady_clock;
    PoseUpdate update;
    const auto start = Clock::now();
    for (std::size_t d = 0; d < drawables_.size(); ++d) {
        Drawable& drawable = drawables_[d];
        const scene::MeshInstance& instance = flat.meshes.at(static_cast<std::size_t>(drawable.meshInstance));
        if (!drawable.moves() && instance.world == drawable.world) continue; // a still object keeps its box
        const scene::Primitive& primitive = scene_->meshes.at(static_cast<std::size_t>(drawable.mesh))
                                                .primitives.at(static_cast<std::size_t>(drawable.primitive));
        pose(drawable, instance, primitive);
        objectBvh_.setBox(static_cast<std::uint32_t>(d), {drawable.worldBoundsMin, drawable.worldBoundsMax});
        ++update.moved;
    }
    const auto posed = Clock::now();
    if (update.moved > 0) update.rebuilt = objectBvh_.refitOrRebuild();
    update.boundsMs = std::chrono::duration<double, std::milli>(posed - start).count();
    update.refitMs = std::chrono::duration<double, std::milli>(Clock::now() - posed).count();
    return update;
}

GpuScene::GpuScene(const scene::Scene& scene, const scene::FlatScene& flat,
                   const TextureSettings& textureSettings)
    : scene_(&scene) {
    for (const auto& mesh : scene.meshes) {
        auto& uploaded = primitives_.emplace_back();
        for (const auto& primitive : mesh.primitives)
            uploaded.push_back(uploadPrimitive(primitive, bufferBytes_));
    }
    for (const auto& sampler : scene.samplers)
        samplers_.push_back(makeSampler(sampler, textureSettings.maxAnisotropy));
    samplers_.push_back(makeSampler(scene::Sampler{}, textureSettings.maxAnisotropy));

    std::vector<bool> materialUsed(scene.materials.size() + 1, false);
    // Per material, the vertex features every primitive drawn with it has (AND over them).
    std::vector<std::uint32_t> materialVertexFeatures(scene.materials.size() + 1, ~0u);
    for (std::size_t i = 0; i < flat.meshes.size(); ++i) {
        const auto& instance = flat.meshes[i];
        const auto& mesh = scene.meshes.at(static_cast<std::size_t>(instance.mesh));
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
            const auto& primitive = mesh.primitives[p];
            if (primitive.positions.empty()) continue;
            Drawable drawable;
            drawable.meshInstance = static_cast<int>(i);
            drawable.node = instance.node;
            drawable.mesh = instance.mesh;
            drawable.primitive = static_cast<int>(p);
            if (instance.instance >= 0) drawable.instanceGroup = instance.node;
            if (instance.skin >= 0 && !primitive.influences.empty())
                drawable.jointBoxes =
                    scene::jointBindBoxes(primitive, scene.skins.at(static_cast<std::size_t>(instance.skin)));
            pose(drawable, instance, primitive);
            drawables_.push_back(std::move(drawable));
            const int material = primitive.material;
            const std::size_t slot =
                material < 0 ? scene.materials.size() : static_cast<std::size_t>(material);
            materialUsed[slot] = true;
            materialVertexFeatures[slot] &=
                primitives_[static_cast<std::size_t>(instance.mesh)][p].vertexFeatures;
        }
    }

    // The glTF default material has roughness 1: it never lowers the minimum.
    // Textures are uploaded only for materials some drawable uses, once per (image, color space).
    materialTextures_.resize(scene.materials.size() + 1);
    for (std::size_t m = 0; m < scene.materials.size(); ++m) {
        if (!materialUsed[m]) continue;
        const auto& material = scene.materials[m];
        auto& textures = materialTextures_[m];
        if (material.unlit) {
            // KHR_materials_unlit: only the base color is sampled (no other map is uploaded). The
            // G-buffer stores the color as emission over a surface that reflects nothing (gbuffer.frag,
            // UNLIT_MATERIAL), which needs the specular and emission targets.
            textures.baseColor = textureFor(material.baseColorTexture, true);
            features_.specularTarget = true;
            features_.emission = true;
            continue;
        }
        // Packed only where every primitive drawn with the material samples both carriers: it has their
        // TEXCOORD set and tangents (primitiveVariant's NORMAL_MAP), so no primitive needs the map itself.
        const int uvSet = material.baseColorTexture.effectiveTexCoord();
        const std::uint32_t carriersSampled = VERTEX_TANGENTS | (uvSet == 1 ? VERTEX_UV1 : VERTEX_UV0);
        if (uvSet <= 1 && canCarryMetallicRoughnessInAlpha(scene, material) &&
            (materialVertexFeatures[m] & carriersSampled) == carriersSampled) {
            textures.baseColor = textureFor(material.baseColorTexture, true,
                                            &material.metallicRoughnessTexture, ROUGHNESS_CHANNEL);
            textures.normal =
                normalMapFor(material.normalTexture, &material.metallicRoughnessTexture, METALLIC_CHANNEL);
            textures.metallicRoughnessInAlpha = true;
        } else {
            textures.baseColor = textureFor(material.baseColorTexture, true);
            textures.metallicRoughness = textureFor(material.metallicRoughnessTexture, false);
            textures.normal = normalMapFor(material.normalTexture);
        }
        textures.occlusion = textureFor(material.occlusionTexture, false);
        textures.emissive = textureFor(material.emissiveTexture, true);
        if (material.hasClearcoat()) {
            textures.clearcoat = textureFor(material.clearcoatTexture, false);
            textures.clearcoatRoughness = textureFor(material.clearcoatRoughnessTexture, false);
            textures.clearcoatNormal = normalMapFor(material.clearcoatNormalTexture);
            features_.coatTarget = true;
        }
        if (material.hasSheen()) {
            const scene::TextureRef &color = material.sheenColorTexture,
                                    &roughness = material.sheenRoughnessTexture;
            textures.sheenColor = textureFor(color, true);
            // One RGBA image read at the same coordinates: its alpha is the roughness, and no second copy
            // of it (linear) is uploaded.
            textures.sheenRoughnessInColor =
                textures.sheenColor && roughness.texture == color.texture && roughness.mapsLike(color);
            if (!textures.sheenRoughnessInColor) textures.sheenRoughness = textureFor(roughness, false);
            features_.sheenTarget = true;
        }
        if (material.hasAnisotropy()) {
            textures.anisotropy = textureFor(material.anisotropyTexture, false);
            features_.anisotropyTarget = true;
        }
        if (material.hasIridescence()) {
            textures.iridescence = textureFor(material.iridescenceTexture, false);
            textures.iridescenceThickness = textureFor(material.iridescenceThicknessTexture, false);
            features_.iridescenceTarget = true;
        }
        if (material.usesSpecularExtension) {
            textures.specular = textureFor(material.specularTexture, false);
            textures.specularColor = textureFor(material.specularColorTexture, true);
            features_.specularTarget = true;
        }
        if (glm::any(glm::greaterThan(material.emission(), glm::vec3(0.0f)))) features_.emission = true;
        float leastGreen = 1.0f;
        if (material.metallicRoughnessTexture.present()) {
            const int image =
                scene.textures.at(static_cast<std::size_t>(material.metallicRoughnessTexture.texture)).image;
            if (image >= 0) {
                const auto& pixels = scene.images.at(static_cast<std::size_t>(image)).rgba;
                std::uint8_t least = 255;
                for (std::size_t i = 1; i < pixels.size(); i += 4) least = std::min(least, pixels[i]);
                leastGreen = static_cast<float>(least) / 255.0f;
            }
        }
        minimumRoughness_ = std::min(minimumRoughness_, material.roughnessFactor * leastGreen);
    }

    // The sheen's, anisotropy's and iridescence's maps (and the sheen's albedo table) sit on units past
    // the 16 GL 4.5 guarantees a stage (constants.glsl).
    if (features_.sheenTarget || features_.anisotropyTarget || features_.iridescenceTarget) {
        const int needed = features_.iridescenceTarget  ? shading::MATERIAL_IRIDESCENCE_THICKNESS_UNIT + 1
                           : features_.anisotropyTarget ? shading::MATERIAL_ANISOTROPY_UNIT + 1
                                                        : shading::SHEEN_ALBEDO_UNIT + 1;
        GLint units = 0;
        glGetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &units);
        if (units < needed)
            throw std::out_of_range(scene.sourcePath + ": this scene's materials (KHR_materials_sheen, " +
                                    "anisotropy or iridescence) need " + std::to_string(needed) +
                                    " fragment texture units, this OpenGL context has " +
                                    std::to_string(units) + " (GL_MAX_TEXTURE_IMAGE_UNITS)");
    }
    if (features_.sheenTarget) {
        const std::vector<float>& table = shading::sheenAlbedoTable();
        constexpr int size = shading::SHEEN_ALBEDO_SIZE;
        sheenAlbedo_ = gl::Texture::create2D(GL_R32F, size, size, 1);
        glTextureSubImage2D(sheenAlbedo_.name(), 0, 0, 0, size, size, GL_RED, GL_FLOAT, table.data());
        glTextureParameteri(sheenAlbedo_.name(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(sheenAlbedo_.name(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTextureParameteri(sheenAlbedo_.name(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTextureParameteri(sheenAlbedo_.name(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        textureBytes_ += table.size() * sizeof(float);
    }

    // Each used material's block, once; each primitive's program features, now that the scene's are known.
    materialBlocks_.resize(scene.materials.size() + 1);
    for (std::size_t m = 0; m <= scene.materials.size(); ++m) {
        if (!materialUsed[m]) continue;
        const MaterialBlock block =
            makeMaterialBlock(m < scene.materials.size() ? scene.materials[m] : defaultMaterial_);
        materialBlocks_[m] = gl::Buffer::create(sizeof(MaterialBlock), &block);
    }
    for (auto& mesh : primitives_)
        for (GpuPrimitive& primitive : mesh)
            primitive.variantBits = primitiveVariant(primitive, material(primitive.material),
                                                     textures(primitive.material), features_);
    for (Drawable& drawable : drawables_) {
        const GpuPrimitive& gpu = primitive(drawable.mesh, drawable.primitive);
        drawable.variantBits = gpu.variantBits;
        if (drawable.morphWeights.size() > static_cast<std::size_t>(shading::MAX_MORPH_TARGETS))
            throw std::out_of_range(scene.sourcePath + ": a mesh of " +
                                    std::to_string(drawable.morphWeights.size()) + " morph targets (meshes[" +
                                    std::to_string(drawable.mesh) + "]): Nacre morphs with at most " +
                                    std::to_string(shading::MAX_MORPH_TARGETS) + " targets a mesh");
        if (drawable.skinMatrices.size() > static_cast<std::size_t>(shading::MAX_SKIN_JOINTS))
            throw std::out_of_range(
                scene.sourcePath + ": a skin of " + std::to_string(drawable.skinMatrices.size()) +
                " joints (nodes[" +
                std::to_string(flat.meshes[static_cast<std::size_t>(drawable.meshInstance)].node) +
                "]): Nacre skins with at most " + std::to_string(shading::MAX_SKIN_JOINTS) +
                " joints a mesh");
        if (!drawable.skinMatrices.empty()) {
            drawable.variantBits |= variantBit("gbuffer", "HAS_SKIN");
            if (gpu.influenceSets > 1) drawable.variantBits |= variantBit("gbuffer", "HAS_SKIN_8");
        }
        if (!drawable.morphWeights.empty()) drawable.variantBits |= variantBit("gbuffer", "HAS_MORPH");
        if (drawable.instanceGroup >= 0) drawable.variantBits |= variantBit("gbuffer", "HAS_INSTANCES");
        features_.drawData = features_.drawData || drawable.needsDrawData();
        features_.unlitPrimitives = features_.unlitPrimitives || gpu.unlit;
    }

    // The draw order, once: by program, then material (the flat scene's order within one), so that a
    // frame's visible drawables, kept in this order, set each program's frame values and bind each
    // material once, with no per-frame sort. The object BVH indexes the drawables in this order.
    std::stable_sort(drawables_.begin(), drawables_.end(), [&](const Drawable& a, const Drawable& b) {
        const GpuPrimitive &pa = primitive(a.mesh, a.primitive), &pb = primitive(b.mesh, b.primitive);
        if (a.variantBits != b.variantBits) return a.variantBits < b.variantBits;
        if (pa.material != pb.material) return pa.material < pb.material;
        if (a.instanceGroup != b.instanceGroup) return a.instanceGroup < b.instanceGroup;
        return a.instanceGroup >= 0 && (a.mesh != b.mesh ? a.mesh < b.mesh : a.primitive < b.primitive);
    });
    // The object BVH over the drawables' double world boxes (docs/spatial.md).
    {
        std::vector<spatial::BoxD> boxes;
        boxes.reserve(drawables_.size());
        for (const Drawable& drawable : drawables_)
            boxes.push_back({drawable.worldBoundsMin, drawable.worldBoundsMax});
        objectBvh_.build(boxes);
    }
}

GLuint GpuScene::textureFor(const scene::TextureRef& ref, bool srgb, const scene::TextureRef* alphaFrom,
                            int alphaChannel, bool unitNormals) {
    if (!ref.present()) return 0;
    const auto& texture = scene_->textures.at(static_cast<std::size_t>(ref.texture));
    if (texture.image < 0) return 0;
    TextureKey key{texture.image, srgb};
    key.unitNormals = unitNormals;
    if (alphaFrom) {
        key.alphaImage = scene_->textures.at(static_cast<std::size_t>(alphaFrom->texture)).image;
        key.alphaChannel = alphaChannel;
    }
    if (auto found = textures_.find(key); found != textures_.end()) return found->second.name();
    const auto& image = scene_->images.at(static_cast<std::size_t>(texture.image));
    std::vector<std::uint8_t> packed;
    if (alphaFrom)
        packed =
            withAlphaFrom(image, scene_->images.at(static_cast<std::size_t>(key.alphaImage)), alphaChannel);
    if (unitNormals) {
        if (!alphaFrom) packed = image.rgba;
        normalizeNormalTexels(packed);
    }
    const std::uint8_t* pixels = alphaFrom || unitNormals ? packed.data() : image.rgba.data();
    const int levels = 1 + static_cast<int>(std::floor(std::log2(std::max(image.width, image.height))));
    // Color textures (base color, emissive, specular color) are sRGB-encoded (glTF 2.0 §3.9.2);
    // sampling an SRGB8_ALPHA8 texture decodes before filtering, as the spec expects.
    gl::Texture uploaded =
        gl::Texture::create2D(srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, image.width, image.height, levels);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Rows go up in file order: texture coordinate (0,0) is the image's first (top-left) pixel, as
    // glTF's UV convention wants, with no flip.
    glTextureSubImage2D(uploaded.name(), 0, 0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE,
                        pixels);
    glGenerateTextureMipmap(uploaded.name());
    textureBytes_ +=
        static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4 * 4 / 3;
    const GLuint name = uploaded.name();
    textures_.emplace(key, std::move(uploaded));
    return name;
}

const GpuPrimitive& GpuScene::primitive(int mesh, int primitive) const {
    return primitives_.at(static_cast<std::size_t>(mesh)).at(static_cast<std::size_t>(primitive));
}

const scene::Material& GpuScene::material(int index) const {
    return index < 0 ? defaultMaterial_ : scene_->materials.at(static_cast<std::size_t>(index));
}

const MaterialTextures& GpuScene::textures(int material) const {
    return materialTextures_.at(material < 0 ? scene_->materials.size() : static_cast<std::size_t>(material));
}

GLuint GpuScene::materialBlock(int material) const {
    return materialBlocks_.at(material < 0 ? scene_->materials.size() : static_cast<std::size_t>(material))
        .name();
}

GLuint GpuScene::sampler(int texture) const {
    const int index = texture >= 0 ? scene_->textures.at(static_cast<std::size_t>(texture)).sampler : -1;
    return samplers_.at(index < 0 ? samplers_.size() - 1 : static_cast<std::size_t>(index)).name();
}

} // namespace nacre::render
