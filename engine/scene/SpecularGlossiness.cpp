#include "scene/SpecularGlossiness.h"

#include "shading/ColorSpace.h"

#include <algorithm>
#include <cmath>

namespace nacre::scene {
namespace {

// three.pbrUtilities.js's constants: the dielectric F0 of metallic-roughness (glTF 2.0 Appendix B) and
// the guard of its divisions.
constexpr float DIELECTRIC_SPECULAR = 0.04f;
constexpr float EPSILON = 1e-6f;

float perceivedBrightness(const glm::vec3& c) {
    return std::sqrt(0.299f * c.x * c.x + 0.587f * c.y * c.y + 0.114f * c.z * c.z);
}

// The metallic m for which the dielectric and metallic specular mix reproduces the perceived specular
// brightness: a quadratic in m (three.pbrUtilities.js's solveMetallic).
float solveMetallic(float diffuse, float specular, float oneMinusSpecularStrength) {
    if (specular < DIELECTRIC_SPECULAR) return 0.0f;
    const float a = DIELECTRIC_SPECULAR;
    const float b = diffuse * oneMinusSpecularStrength / (1.0f - DIELECTRIC_SPECULAR) + specular -
                    2.0f * DIELECTRIC_SPECULAR;
    const float c = DIELECTRIC_SPECULAR - specular;
    const float d = std::max(b * b - 4.0f * a * c, 0.0f);
    return std::clamp((-b + std::sqrt(d)) / (2.0f * a), 0.0f, 1.0f);
}

bool hasAuthoredMetallicRoughness(const Material& m) {
    return m.baseColorTexture.present() || m.metallicRoughnessTexture.present() ||
           m.baseColorFactor != glm::vec4(1.0f) || m.metallicFactor != 1.0f || m.roughnessFactor != 1.0f;
}

const Image* imageOf(const Scene& scene, const TextureRef& ref) {
    if (!ref.present()) return nullptr;
    const int image = scene.textures.at(static_cast<std::size_t>(ref.texture)).image;
    if (image < 0) return nullptr;
    const Image& result = scene.images.at(static_cast<std::size_t>(image));
    return result.width > 0 && result.height > 0 ? &result : nullptr;
}

// The texel of `image` nearest to the centre of output texel (x, y) of a width x height grid.
const std::uint8_t* nearest(const Image& image, int x, int y, int width, int height) {
    const int sx = std::min(image.width - 1, (2 * x + 1) * image.width / (2 * width));
    const int sy = std::min(image.height - 1, (2 * y + 1) * image.height / (2 * height));
    return &image.rgba[(static_cast<std::size_t>(sy) * static_cast<std::size_t>(image.width) +
                        static_cast<std::size_t>(sx)) *
                       4];
}

std::uint8_t unorm8(float v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

} // namespace

MetallicRoughnessValues toMetallicRoughness(const glm::vec3& diffuse, float opacity,
                                            const glm::vec3& specular, float glossiness) {
    const float oneMinusSpecularStrength = 1.0f - std::max({specular.x, specular.y, specular.z});
    MetallicRoughnessValues result;
    result.metallic =
        solveMetallic(perceivedBrightness(diffuse), perceivedBrightness(specular), oneMinusSpecularStrength);
    const glm::vec3 fromDiffuse = diffuse * (oneMinusSpecularStrength / (1.0f - DIELECTRIC_SPECULAR) /
                                             std::max(1.0f - result.metallic, EPSILON));
    const glm::vec3 fromSpecular = (specular - glm::vec3(DIELECTRIC_SPECULAR) * (1.0f - result.metallic)) *
                                   (1.0f / std::max(result.metallic, EPSILON));
    result.baseColor = glm::clamp(glm::mix(fromDiffuse, fromSpecular, result.metallic * result.metallic),
                                  glm::vec3(0.0f), glm::vec3(1.0f));
    result.opacity = opacity;
    result.roughness = std::clamp(1.0f - glossiness, 0.0f, 1.0f);
    return result;
}

std::size_t convertSpecularGlossiness(Scene& scene, std::vector<std::string>& warnings) {
    std::size_t converted = 0;
    for (std::size_t m = 0; m < scene.materials.size(); ++m) {
        Material& material = scene.materials[m];
        if (!material.specularGlossiness || hasAuthoredMetallicRoughness(material)) continue;
        const SpecularGlossiness sg = *material.specularGlossiness;
        const Image* diffuseImage = imageOf(scene, sg.diffuseTexture);
        const Image* sgImage = imageOf(scene, sg.specularGlossinessTexture);
        if (diffuseImage && sgImage && !sg.diffuseTexture.mapsLike(sg.specularGlossinessTexture)) {
            warnings.push_back("KHR_materials_pbrSpecularGlossiness: the diffuse and specular-glossiness "
                               "textures use different TEXCOORD sets or transforms: the specular-glossiness "
                               "texture is ignored, its factors used (materials[" +
                               std::to_string(m) + "])");
            sgImage = nullptr;
        }
        ++converted;
        if (!diffuseImage && !sgImage) {
            const MetallicRoughnessValues values = toMetallicRoughness(
                glm::vec3(sg.diffuseFactor), sg.diffuseFactor.w, sg.specularFactor, sg.glossinessFactor);
            material.baseColorFactor = glm::vec4(values.baseColor, values.opacity);
            material.metallicFactor = values.metallic;
            material.roughnessFactor = values.roughness;
            continue;
        }
        // Baked at the larger source size, each source sampled at its nearest texel.
        const int width = std::max(diffuseImage ? diffuseImage->width : 0, sgImage ? sgImage->width : 0);
        const int height = std::max(diffuseImage ? diffuseImage->height : 0, sgImage ? sgImage->height : 0);
        Image baseColor, metallicRoughness;
        baseColor.name =
            "base color converted from specular-glossiness (materials[" + std::to_string(m) + "])";
        metallicRoughness.name =
            "metallic-roughness converted from specular-glossiness (materials[" + std::to_string(m) + "])";
        baseColor.width = metallicRoughness.width = width;
        baseColor.height = metallicRoughness.height = height;
        const std::size_t bytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4;
        baseColor.rgba.resize(bytes);
        metallicRoughness.rgba.resize(bytes);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                glm::vec3 diffuse(sg.diffuseFactor);
                float opacity = sg.diffuseFactor.w;
                if (diffuseImage) {
                    const std::uint8_t* t = nearest(*diffuseImage, x, y, width, height);
                    diffuse *= shading::srgbToLinear(glm::vec3(t[0], t[1], t[2]) / 255.0f);
                    opacity *= static_cast<float>(t[3]) / 255.0f;
                }
                glm::vec3 specular = sg.specularFactor;
                float glossiness = sg.glossinessFactor;
                if (sgImage) {
                    const std::uint8_t* t = nearest(*sgImage, x, y, width, height);
                    specular *= shading::srgbToLinear(glm::vec3(t[0], t[1], t[2]) / 255.0f);
                    glossiness *= static_cast<float>(t[3]) / 255.0f;
                }
                const MetallicRoughnessValues values =
                    toMetallicRoughness(diffuse, opacity, specular, glossiness);
                const glm::vec3 encoded = shading::linearToSrgb(values.baseColor);
                const std::size_t at = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                                        static_cast<std::size_t>(x)) *
                                       4;
                baseColor.rgba[at] = unorm8(encoded.x);
                baseColor.rgba[at + 1] = unorm8(encoded.y);
                baseColor.rgba[at + 2] = unorm8(encoded.z);
                baseColor.rgba[at + 3] = unorm8(values.opacity);
                metallicRoughness.rgba[at] = 0;
                metallicRoughness.rgba[at + 1] = unorm8(values.roughness);
                metallicRoughness.rgba[at + 2] = unorm8(values.metallic);
                metallicRoughness.rgba[at + 3] = 255;
            }
        const TextureRef& mapping = diffuseImage ? sg.diffuseTexture : sg.specularGlossinessTexture;
        const int sampler = scene.textures.at(static_cast<std::size_t>(mapping.texture)).sampler;
        auto append = [&](Image image) {
            scene.images.push_back(std::move(image));
            scene.textures.push_back(Texture{static_cast<int>(scene.images.size() - 1), sampler});
            TextureRef ref = mapping;
            ref.texture = static_cast<int>(scene.textures.size() - 1);
            return ref;
        };
        material.baseColorTexture = append(std::move(baseColor));
        material.metallicRoughnessTexture = append(std::move(metallicRoughness));
        material.baseColorFactor = glm::vec4(1.0f);
        material.metallicFactor = 1.0f;
        material.roughnessFactor = 1.0f;
    }
    return converted;
}

} // namespace nacre::scene
