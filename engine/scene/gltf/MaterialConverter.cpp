#include "MaterialConverter.h"

#include "ExtensionValues.h"

#include <algorithm>
#include <cmath>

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
    // KHR_materials_unlit has no properties: its presence is the whole of it.
    if (findExtension(source.extensions, "KHR_materials_unlit", context, where)) material.unlit = true;
    if (const auto* coat = findExtension(source.extensions, "KHR_materials_clearcoat", context, where)) {
        const std::string place = where + ".extensions.KHR_materials_clearcoat";
        const auto unitInterval = [&](const char* key) {
            const double value = optionalNumber(*coat, key, context, place).value_or(0.0);
            if (!(value >= 0.0 && value <= 1.0))
                context.fail(std::string(key) + " must be in [0, 1]", place + "." + key);
            return static_cast<float>(value);
        };
        material.clearcoatFactor = unitInterval("clearcoatFactor");
        material.clearcoatRoughnessFactor = unitInterval("clearcoatRoughnessFactor");
        material.clearcoatTexture = textureRefFromValue(*coat, "clearcoatTexture", textures, context, place);
        material.clearcoatRoughnessTexture =
            textureRefFromValue(*coat, "clearcoatRoughnessTexture", textures, context, place);
        material.clearcoatNormalTexture =
            textureRefFromValue(*coat, "clearcoatNormalTexture", textures, context, place);
        if (coat->Has("clearcoatNormalTexture") && coat->Get("clearcoatNormalTexture").IsObject())
            material.clearcoatNormalScale =
                static_cast<float>(optionalNumber(coat->Get("clearcoatNormalTexture"), "scale", context,
                                                  place + ".clearcoatNormalTexture")
                                       .value_or(1.0));
    }
    if (const auto* sheen = findExtension(source.extensions, "KHR_materials_sheen", context, where)) {
        const std::string place = where + ".extensions.KHR_materials_sheen";
        const glm::dvec3 color =
            optionalVector<3>(*sheen, "sheenColorFactor", context, place).value_or(glm::dvec3(0.0));
        for (int c = 0; c < 3; ++c)
            if (!(color[c] >= 0.0 && color[c] <= 1.0))
                context.fail("sheenColorFactor components must be in [0, 1]", place + ".sheenColorFactor");
        material.sheenColorFactor = glm::vec3(color);
        const double roughness = optionalNumber(*sheen, "sheenRoughnessFactor", context, place).value_or(0.0);
        if (!(roughness >= 0.0 && roughness <= 1.0))
            context.fail("sheenRoughnessFactor must be in [0, 1]", place + ".sheenRoughnessFactor");
        material.sheenRoughnessFactor = static_cast<float>(roughness);
        material.sheenColorTexture =
            textureRefFromValue(*sheen, "sheenColorTexture", textures, context, place);
        material.sheenRoughnessTexture =
            textureRefFromValue(*sheen, "sheenRoughnessTexture", textures, context, place);
    }
    if (const auto* anisotropy =
            findExtension(source.extensions, "KHR_materials_anisotropy", context, where)) {
        const std::string place = where + ".extensions.KHR_materials_anisotropy";
        const double strength =
            optionalNumber(*anisotropy, "anisotropyStrength", context, place).value_or(0.0);
        if (!(strength >= 0.0 && strength <= 1.0))
            context.fail("anisotropyStrength must be in [0, 1]", place + ".anisotropyStrength");
        const double rotation =
            optionalNumber(*anisotropy, "anisotropyRotation", context, place).value_or(0.0);
        if (!std::isfinite(rotation))
            context.fail("anisotropyRotation must be finite", place + ".anisotropyRotation");
        material.anisotropyStrength = static_cast<float>(strength);
        material.anisotropyRotation = static_cast<float>(rotation);
        material.anisotropyTexture =
            textureRefFromValue(*anisotropy, "anisotropyTexture", textures, context, place);
    }
    if (const auto* film = findExtension(source.extensions, "KHR_materials_iridescence", context, where)) {
        const std::string place = where + ".extensions.KHR_materials_iridescence";
        const auto number = [&](const char* key, double fallback) {
            const double value = optionalNumber(*film, key, context, place).value_or(fallback);
            if (!std::isfinite(value)) context.fail(std::string(key) + " must be finite", place + "." + key);
            return value;
        };
        const double factor = number("iridescenceFactor", 0.0);
        if (!(factor >= 0.0 && factor <= 1.0))
            context.fail("iridescenceFactor must be in [0, 1]", place + ".iridescenceFactor");
        const double ior = number("iridescenceIor", 1.3);
        if (!(ior >= 1.0)) context.fail("iridescenceIor must be >= 1", place + ".iridescenceIor");
        const double minimum = number("iridescenceThicknessMinimum", 100.0);
        const double maximum = number("iridescenceThicknessMaximum", 400.0);
        if (!(minimum >= 0.0))
            context.fail("iridescenceThicknessMinimum must be >= 0", place + ".iridescenceThicknessMinimum");
        if (!(maximum >= 0.0))
            context.fail("iridescenceThicknessMaximum must be >= 0", place + ".iridescenceThicknessMaximum");
        material.iridescenceFactor = static_cast<float>(factor);
        material.iridescenceIor = static_cast<float>(ior);
        material.iridescenceThicknessMinimum = static_cast<float>(minimum);
        material.iridescenceThicknessMaximum = static_cast<float>(maximum);
        material.iridescenceTexture =
            textureRefFromValue(*film, "iridescenceTexture", textures, context, place);
        material.iridescenceThicknessTexture =
            textureRefFromValue(*film, "iridescenceThicknessTexture", textures, context, place);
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
    if (const auto* sg =
            findExtension(source.extensions, "KHR_materials_pbrSpecularGlossiness", context, where)) {
        const std::string place = where + ".extensions.KHR_materials_pbrSpecularGlossiness";
        SpecularGlossiness record;
        record.diffuseFactor =
            glm::vec4(optionalVector<4>(*sg, "diffuseFactor", context, place).value_or(glm::dvec4(1.0)));
        record.specularFactor =
            glm::vec3(optionalVector<3>(*sg, "specularFactor", context, place).value_or(glm::dvec3(1.0)));
        record.glossinessFactor =
            static_cast<float>(optionalNumber(*sg, "glossinessFactor", context, place).value_or(1.0));
        for (int c = 0; c < 4; ++c)
            if (!(record.diffuseFactor[c] >= 0.0f && record.diffuseFactor[c] <= 1.0f))
                context.fail("diffuseFactor components must be in [0, 1]", place + ".diffuseFactor");
        for (int c = 0; c < 3; ++c)
            if (!(record.specularFactor[c] >= 0.0f && record.specularFactor[c] <= 1.0f))
                context.fail("specularFactor components must be in [0, 1]", place + ".specularFactor");
        if (!(record.glossinessFactor >= 0.0f && record.glossinessFactor <= 1.0f))
            context.fail("glossinessFactor must be in [0, 1]", place + ".glossinessFactor");
        record.diffuseTexture = textureRefFromValue(*sg, "diffuseTexture", textures, context, place);
        record.specularGlossinessTexture =
            textureRefFromValue(*sg, "specularGlossinessTexture", textures, context, place);
        material.specularGlossiness = record;
    }
}

// ---- NACRE_materials_displacement and NACRE_texture_procedural (docs/displacement.md) ----------

constexpr int kMaxSubdivisions = 12; // 4^12 = 16.7 million triangles per input triangle
constexpr int kMaxOctaves = 16;      // beyond, the octaves are finer than a float UV can tell apart
constexpr int kMaxBakeResolution = 4096;

std::optional<std::string> optionalString(const tinygltf::Value& object, const std::string& key,
                                          const LoadContext& context, const std::string& where) {
    if (!object.IsObject() || !object.Has(key)) return std::nullopt;
    const tinygltf::Value& value = object.Get(key);
    if (!value.IsString()) context.fail("'" + key + "' is not a string", where + "." + key);
    return value.Get<std::string>();
}

PerlinNoiseParams perlinParams(const tinygltf::Value& object, const LoadContext& context,
                               const std::string& where) {
    if (!object.IsObject()) context.fail("procedural is not an object", where);
    const auto type = optionalString(object, "type", context, where);
    if (!type) context.fail("procedural has no 'type'", where);
    if (*type != "perlin")
        context.fail("procedural type \"" + *type + "\" is not supported (\"perlin\")", where + ".type");
    PerlinNoiseParams params;
    const double frequency = optionalNumber(object, "frequency", context, where).value_or(params.frequency);
    if (!(frequency > 0.0) || frequency > 1e6)
        context.fail("frequency must be in (0, 1e6]", where + ".frequency");
    params.frequency = static_cast<float>(frequency);
    params.octaves = optionalInteger(object, "octaves", context, where).value_or(params.octaves);
    if (params.octaves < 1 || params.octaves > kMaxOctaves)
        context.fail("octaves must be 1.." + std::to_string(kMaxOctaves), where + ".octaves");
    const double seed = optionalNumber(object, "seed", context, where).value_or(0.0);
    if (!(seed >= 0.0) || seed > 4294967295.0 || seed != std::floor(seed))
        context.fail("seed must be an integer in [0, 2^32)", where + ".seed");
    params.seed = static_cast<std::uint32_t>(seed);
    return params;
}

Displacement displacementExtension(const tinygltf::Value& extension, const std::vector<Texture>& textures,
                                   LoadContext& context, const std::string& place) {
    Displacement displacement;
    const bool hasTexture = extension.Has("texture");
    const bool hasProcedural = extension.Has("procedural");
    if (hasTexture == hasProcedural)
        context.fail(hasTexture ? "give either 'texture' or 'procedural', not both"
                                : "needs a height source: 'texture' or 'procedural'",
                     place);
    if (hasTexture) {
        displacement.texture = textureRefFromValue(extension, "texture", textures, context, place);
        if (!displacement.texture.present())
            context.warn("the height texture has no image Nacre can read: height = offset",
                         place + ".texture");
    } else {
        displacement.procedural = perlinParams(extension.Get("procedural"), context, place + ".procedural");
        displacement.texture.texCoord =
            optionalInteger(extension.Get("procedural"), "texCoord", context, place + ".procedural")
                .value_or(0);
        if (displacement.texture.texCoord < 0)
            context.fail("negative texCoord", place + ".procedural.texCoord");
    }
    const double factor = optionalNumber(extension, "factor", context, place).value_or(1.0);
    const double offset = optionalNumber(extension, "offset", context, place).value_or(0.0);
    if (!std::isfinite(static_cast<float>(factor)))
        context.fail("factor is not a finite float", place + ".factor");
    if (!std::isfinite(static_cast<float>(offset)))
        context.fail("offset is not a finite float", place + ".offset");
    displacement.factor = static_cast<float>(factor);
    displacement.offset = static_cast<float>(offset);
    displacement.subdivisions = optionalInteger(extension, "subdivisions", context, place).value_or(0);
    if (displacement.subdivisions < 0 || displacement.subdivisions > kMaxSubdivisions)
        context.fail("subdivisions must be 0.." + std::to_string(kMaxSubdivisions), place + ".subdivisions");
    const std::string scheme = optionalString(extension, "scheme", context, place).value_or("loop");
    if (scheme == "loop")
        displacement.scheme = Displacement::Scheme::Loop;
    else if (scheme == "linear")
        displacement.scheme = Displacement::Scheme::Linear;
    else
        context.fail("scheme \"" + scheme + "\" is neither \"loop\" nor \"linear\"", place + ".scheme");
    const std::string normals = optionalString(extension, "normals", context, place).value_or("angle");
    if (normals == "uniform")
        displacement.normals = Displacement::Normals::Uniform;
    else if (normals == "angle")
        displacement.normals = Displacement::Normals::Angle;
    else if (normals == "area")
        displacement.normals = Displacement::Normals::Area;
    else
        context.fail("normals \"" + normals + "\" is not uniform, angle or area", place + ".normals");
    return displacement;
}

float unitInterval(double value, const LoadContext& context, const std::string& where) {
    if (!(value >= 0.0 && value <= 1.0)) context.fail("value must be in [0, 1]", where);
    return static_cast<float>(value);
}

ProceduralTexture proceduralTexture(const tinygltf::Value& object, bool color, const LoadContext& context,
                                    const std::string& place) {
    ProceduralTexture texture;
    texture.noise = perlinParams(object, context, place);
    texture.texCoord = optionalInteger(object, "texCoord", context, place).value_or(0);
    if (texture.texCoord < 0) context.fail("negative texCoord", place + ".texCoord");
    texture.resolution = optionalInteger(object, "resolution", context, place).value_or(256);
    if (texture.resolution < 1 || texture.resolution > kMaxBakeResolution)
        context.fail("resolution must be 1.." + std::to_string(kMaxBakeResolution), place + ".resolution");
    if (color) {
        const glm::dvec3 low = optionalVector<3>(object, "low", context, place).value_or(glm::dvec3(0.0));
        const glm::dvec3 high = optionalVector<3>(object, "high", context, place).value_or(glm::dvec3(1.0));
        for (int i = 0; i < 3; ++i) {
            unitInterval(low[i], context, place + ".low");
            unitInterval(high[i], context, place + ".high");
        }
        texture.low = glm::vec4(glm::vec3(low), 1.0f);
        texture.high = glm::vec4(glm::vec3(high), 1.0f);
    } else {
        texture.low = glm::vec4(unitInterval(optionalNumber(object, "low", context, place).value_or(0.0),
                                             context, place + ".low"));
        texture.high = glm::vec4(unitInterval(optionalNumber(object, "high", context, place).value_or(1.0),
                                              context, place + ".high"));
    }
    return texture;
}

void convertNacreExtensions(const tinygltf::Material& source, Material& material,
                            const std::vector<Texture>& textures, LoadContext& context,
                            const std::string& where) {
    if (const auto* extension =
            findExtension(source.extensions, "NACRE_materials_displacement", context, where))
        material.displacement = displacementExtension(*extension, textures, context,
                                                      where + ".extensions.NACRE_materials_displacement");
    if (const auto* extension =
            findExtension(source.extensions, "NACRE_texture_procedural", context, where)) {
        const std::string place = where + ".extensions.NACRE_texture_procedural";
        if (!extension->Has("baseColor") && !extension->Has("roughness"))
            context.fail("needs 'baseColor' or 'roughness'", place);
        if (extension->Has("baseColor")) {
            if (material.baseColorTexture.present())
                context.warn("the procedural base color replaces baseColorTexture", place + ".baseColor");
            material.proceduralBaseColor =
                proceduralTexture(extension->Get("baseColor"), true, context, place + ".baseColor");
        }
        if (extension->Has("roughness")) {
            if (material.metallicRoughnessTexture.present())
                context.warn("the procedural roughness replaces metallicRoughnessTexture (metallic = factor)",
                             place + ".roughness");
            material.proceduralRoughness =
                proceduralTexture(extension->Get("roughness"), false, context, place + ".roughness");
        }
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
    convertNacreExtensions(source, material, textures, context, where);
    return material;
}

} // namespace

std::vector<Image> convertImages(tinygltf::Model& model, const std::vector<bool>& undecoded,
                                 const LoadContext& context) {
    std::vector<Image> images;
    images.reserve(model.images.size());
    for (std::size_t i = 0; i < model.images.size(); ++i) {
        tinygltf::Image& source = model.images[i];
        if (i < undecoded.size() && undecoded[i]) {
            images.push_back(Image{imageLabel(source, i), 0, 0, {}});
            continue;
        }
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
