#include "MaterialConverter.h"

#include "ExtensionValues.h"

#include <algorithm>

namespace nacre::scene::gltf {
namespace {

constexpr int kGlNearest = 0x2600;
constexpr int kGlLinear = 0x2601;
constexpr int kGlNearestMipmapNearest = 0x2700;
constexpr int kGlLinearMipmapLinear = 0x2703;
constexpr int kGlRepeat = 0x2901;
constexpr int kGlClampToEdge = 0x812F;
constexpr int kGlMirroredRepeat = 0x8370;

bool isMagFilter(int value) {
    return value == kGlNearest || value == kGlLinear;
}
bool isMinFilter(int value) {
    return isMagFilter(value) || (value >= kGlNearestMipmapNearest && value <= kGlLinearMipmapLinear);
}
bool isWrap(int value) {
    return value == kGlRepeat || value == kGlClampToEdge || value == kGlMirroredRepeat;
}

std::string imageLabel(const tinygltf::Image& image, std::size_t index) {
    if (!image.name.empty()) return image.name;
    if (!image.uri.empty()) return image.uri; // tinygltf keeps only external uris here, never data:
    return at("images", index);
}

// The texture a reference may point at; -1 when the texture has no image Nacre can sample.
int checkedTexture(int index, const std::vector<Texture>& textures, const LoadContext& context,
                   const std::string& where) {
    if (index < 0) return -1;
    if (static_cast<std::size_t>(index) >= textures.size())
        context.fail("texture index " + std::to_string(index) + " out of range (" +
                         std::to_string(textures.size()) + " textures)",
                     where + ".index");
    return textures[static_cast<std::size_t>(index)].image >= 0 ? index : -1;
}

// KHR_texture_transform: offset, rotation, scale and an optional texCoord override.
std::optional<TextureTransform> textureTransform(const tinygltf::ExtensionMap& extensions,
                                                 const LoadContext& context, const std::string& where) {
    const tinygltf::Value* extension = findExtension(extensions, "KHR_texture_transform", context, where);
    if (!extension) return std::nullopt;
    const std::string place = where + ".extensions.KHR_texture_transform";
    TextureTransform transform;
    transform.offset =
        glm::vec2(optionalVector<2>(*extension, "offset", context, place).value_or(glm::dvec2(0.0)));
    transform.rotation =
        static_cast<float>(optionalNumber(*extension, "rotation", context, place).value_or(0.0));
    transform.scale =
        glm::vec2(optionalVector<2>(*extension, "scale", context, place).value_or(glm::dvec2(1.0)));
    transform.texCoord = optionalInteger(*extension, "texCoord", context, place);
    if (transform.texCoord && *transform.texCoord < 0) context.fail("negative texCoord", place + ".texCoord");
    return transform;
}

TextureRef textureRef(int index, int texCoord, const tinygltf::ExtensionMap& extensions,
                      const std::vector<Texture>& textures, const LoadContext& context,
                      const std::string& where) {
    TextureRef ref;
    ref.texture = checkedTexture(index, textures, context, where);
    if (texCoord < 0) context.fail("negative texCoord", where + ".texCoord");
    ref.texCoord = texCoord;
    if (index >= 0) ref.transform = textureTransform(extensions, context, where);
    return ref;
}

// A textureInfo inside an extension object (tinygltf leaves those as raw Values).
TextureRef textureRefFromValue(const tinygltf::Value& parent, const std::string& key,
                               const std::vector<Texture>& textures, const LoadContext& context,
                               const std::string& where) {
    if (!parent.Has(key)) return {};
    const tinygltf::Value& info = parent.Get(key);
    const std::string place = where + "." + key;
    if (!info.IsObject()) context.fail("textureInfo is not an object", place);
    const auto index = optionalInteger(info, "index", context, place);
    if (!index) context.fail("textureInfo has no index", place);
    tinygltf::ExtensionMap extensions;
    if (info.Has("extensions") && info.Get("extensions").IsObject()) {
        const tinygltf::Value& map = info.Get("extensions");
        for (const auto& name : map.Keys()) extensions[name] = map.Get(name);
    }
    return textureRef(*index, optionalInteger(info, "texCoord", context, place).value_or(0), extensions,
                      textures, context, place);
}

float nonNegative(double value, const LoadContext& context, const std::string& where) {
    if (!(value >= 0.0)) context.fail("value " + std::to_string(value) + " must be >= 0", where);
    return static_cast<float>(value);
}

void convertExtensions(const tinygltf::Material& source, Material& material,
                       const std::vector<Texture>& textures, const LoadContext& context,
                       const std::string& where) {
    if (const auto* strength =
            findExtension(source.extensions, "KHR_materials_emissive_strength", context, where)) {
        const std::string place = where + ".extensions.KHR_materials_emissive_strength";
        material.emissiveStrength = nonNegative(
            optionalNumber(*strength, "emissiveStrength", context, place).value_or(1.0), context, place);
    }
    if (const auto* ior = findExtension(source.extensions, "KHR_materials_ior", context, where)) {
        const std::string place = where + ".extensions.KHR_materials_ior";
        material.ior = static_cast<float>(optionalNumber(*ior, "ior", context, place).value_or(1.5));
        // The extension allows 0 (a "no reflection" convention) or >= 1.
        if (material.ior != 0.0f && material.ior < 1.0f)
            context.fail("ior must be 0 or >= 1", place + ".ior");
        material.usesSpecularExtension = true;
    }
    if (const auto* specular = findExtension(source.extensions, "KHR_materials_specular", context, where)) {
        const std::string place = where + ".extensions.KHR_materials_specular";
        material.specularFactor = nonNegative(
            optionalNumber(*specular, "specularFactor", context, place).value_or(1.0), context, place);
        material.specularColorFactor = glm::vec3(
            optionalVector<3>(*specular, "specularColorFactor", context, place).value_or(glm::dvec3(1.0)));
        material.specularTexture =
            textureRefFromValue(*specular, "specularTexture", textures, context, place);
        material.specularColorTexture =
            textureRefFromValue(*specular, "specularColorTexture", textures, context, place);
        material.usesSpecularExtension = true;
    }
}

Material convertMaterial(const tinygltf::Material& source, std::size_t index,
                         const std::vector<Texture>& textures, LoadContext& context) {
    const std::string where = at("materials", index);
    Material material;
    material.name = source.name;

    const auto& pbr = source.pbrMetallicRoughness;
    const std::string pbrPlace = where + ".pbrMetallicRoughness";
    material.baseColorFactor =
        glm::vec4(vectorOr<4>(pbr.baseColorFactor, glm::dvec4(1.0), context, pbrPlace + ".baseColorFactor"));
    material.metallicFactor = static_cast<float>(pbr.metallicFactor);
    material.roughnessFactor = static_cast<float>(pbr.roughnessFactor);
    material.baseColorTexture =
        textureRef(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord, pbr.baseColorTexture.extensions,
                   textures, context, pbrPlace + ".baseColorTexture");
    material.metallicRoughnessTexture = textureRef(
        pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
        pbr.metallicRoughnessTexture.extensions, textures, context, pbrPlace + ".metallicRoughnessTexture");

    material.normalTexture =
        textureRef(source.normalTexture.index, source.normalTexture.texCoord, source.normalTexture.extensions,
                   textures, context, where + ".normalTexture");
    material.normalScale = static_cast<float>(source.normalTexture.scale);
    material.occlusionTexture =
        textureRef(source.occlusionTexture.index, source.occlusionTexture.texCoord,
                   source.occlusionTexture.extensions, textures, context, where + ".occlusionTexture");
    material.occlusionStrength = static_cast<float>(source.occlusionTexture.strength);
    material.emissiveTexture =
        textureRef(source.emissiveTexture.index, source.emissiveTexture.texCoord,
                   source.emissiveTexture.extensions, textures, context, where + ".emissiveTexture");
    material.emissiveFactor =
        glm::vec3(vectorOr<3>(source.emissiveFactor, glm::dvec3(0.0), context, where + ".emissiveFactor"));

    if (source.alphaMode == "OPAQUE") {
        material.alphaMode = AlphaMode::Opaque;
    } else if (source.alphaMode == "MASK") {
        material.alphaMode = AlphaMode::Mask;
    } else if (source.alphaMode == "BLEND") {
        material.alphaMode = AlphaMode::Blend;
        context.warn("BLEND is not supported yet: drawn opaque",
                     source.name.empty() ? where : where + " \"" + source.name + "\"");
    } else {
        context.fail("unknown alphaMode \"" + source.alphaMode + "\"", where + ".alphaMode");
    }
    material.alphaCutoff = nonNegative(source.alphaCutoff, context, where + ".alphaCutoff");
    material.doubleSided = source.doubleSided;

    convertExtensions(source, material, textures, context, where);
    return material;
}

} // namespace

std::vector<Image> convertImages(tinygltf::Model& model, const LoadContext& context) {
    std::vector<Image> images;
    images.reserve(model.images.size());
    for (std::size_t i = 0; i < model.images.size(); ++i) {
        tinygltf::Image& source = model.images[i];
        // tinygltf only warns when an external image cannot be read; for Nacre it is an error.
        if (source.image.empty() || source.width <= 0 || source.height <= 0)
            context.fail("image file not found or unreadable: \"" + imageLabel(source, i) + "\"",
                         at("images", i));
        Image image;
        image.name = imageLabel(source, i);
        image.width = source.width;
        image.height = source.height;
        image.rgba = std::move(source.image);
        images.push_back(std::move(image));
    }
    return images;
}

std::vector<Sampler> convertSamplers(const tinygltf::Model& model, const LoadContext& context) {
    std::vector<Sampler> samplers;
    for (std::size_t i = 0; i < model.samplers.size(); ++i) {
        const tinygltf::Sampler& source = model.samplers[i];
        const std::string where = at("samplers", i);
        Sampler sampler; // undefined filters keep Scene.h's defaults (§3.8.3 leaves them to us)
        if (source.magFilter != -1) {
            if (!isMagFilter(source.magFilter))
                context.fail("magFilter " + std::to_string(source.magFilter) + " is not NEAREST or LINEAR",
                             where + ".magFilter");
            sampler.magFilter = source.magFilter;
        }
        if (source.minFilter != -1) {
            if (!isMinFilter(source.minFilter))
                context.fail("minFilter " + std::to_string(source.minFilter) +
                                 " is not a GL minification filter",
                             where + ".minFilter");
            sampler.minFilter = source.minFilter;
        }
        if (!isWrap(source.wrapS))
            context.fail("wrapS " + std::to_string(source.wrapS) + " is not a GL wrap mode",
                         where + ".wrapS");
        if (!isWrap(source.wrapT))
            context.fail("wrapT " + std::to_string(source.wrapT) + " is not a GL wrap mode",
                         where + ".wrapT");
        sampler.wrapS = source.wrapS;
        sampler.wrapT = source.wrapT;
        samplers.push_back(sampler);
    }
    return samplers;
}

std::vector<Texture> convertTextures(const tinygltf::Model& model, LoadContext& context) {
    std::vector<Texture> textures;
    for (std::size_t i = 0; i < model.textures.size(); ++i) {
        const tinygltf::Texture& source = model.textures[i];
        const std::string where = at("textures", i);
        if (source.source >= 0 && static_cast<std::size_t>(source.source) >= model.images.size())
            context.fail("image index " + std::to_string(source.source) + " out of range (" +
                             std::to_string(model.images.size()) + " images)",
                         where + ".source");
        if (source.sampler >= 0 && static_cast<std::size_t>(source.sampler) >= model.samplers.size())
            context.fail("sampler index " + std::to_string(source.sampler) + " out of range (" +
                             std::to_string(model.samplers.size()) + " samplers)",
                         where + ".sampler");
        if (source.source < 0)
            context.warn("texture has no source image Nacre can read: materials sample no texture", where);
        textures.push_back(Texture{source.source, source.sampler});
    }
    return textures;
}

std::vector<Material> convertMaterials(const tinygltf::Model& model, const std::vector<Texture>& textures,
                                       LoadContext& context) {
    std::vector<Material> materials;
    for (std::size_t i = 0; i < model.materials.size(); ++i)
        materials.push_back(convertMaterial(model.materials[i], i, textures, context));
    return materials;
}

} // namespace nacre::scene::gltf
