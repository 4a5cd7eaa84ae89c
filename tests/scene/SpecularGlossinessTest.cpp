// KHR_materials_pbrSpecularGlossiness converted to metallic-roughness at load
// (engine/scene/SpecularGlossiness.h): the conversion of one texel against the cases it must keep
// exact, the round trip of metallic-roughness materials through specular-glossiness, and the error
// on SpecGlossVsMetalRough, whose bottle is authored in both models.
#include "scene/SpecularGlossiness.h"

#include "scene/Gltf.h"
#include "shading/ColorSpace.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <gtest/gtest.h>
#include <vector>

namespace nacre::scene {
namespace {

constexpr float F0 = 0.04f; // glTF 2.0 Appendix B's dielectric F0

// A metallic-roughness material as specular-glossiness, the inverse the conversion assumes: F0 =
// mix(0.04, base, metallic) is the specular color, and the diffuse lobe base (1 - 0.04)(1 - metallic)
// is the extension's diffuse (1 - max(specular)).
void toSpecularGlossiness(const glm::vec3& baseColor, float metallic, glm::vec3& diffuse,
                          glm::vec3& specular) {
    specular = glm::mix(glm::vec3(F0), baseColor, metallic);
    const float oneMinusSpecularStrength = 1.0f - std::max({specular.x, specular.y, specular.z});
    diffuse = baseColor * (1.0f - F0) * (1.0f - metallic) / std::max(oneMinusSpecularStrength, 1e-6f);
}

TEST(SpecularGlossiness, ADielectricKeepsItsDiffuseAsBaseColor) {
    const glm::vec3 diffuse(0.5f, 0.3f, 0.2f);
    const auto v = toMetallicRoughness(diffuse, 0.7f, glm::vec3(F0), 0.25f);
    EXPECT_FLOAT_EQ(v.metallic, 0.0f);
    EXPECT_NEAR(glm::length(v.baseColor - diffuse), 0.0f, 1e-6f);
    EXPECT_FLOAT_EQ(v.roughness, 0.75f);
    EXPECT_FLOAT_EQ(v.opacity, 0.7f);
}

TEST(SpecularGlossiness, APureMetalKeepsItsSpecularAsBaseColor) {
    const glm::vec3 gold(1.0f, 0.78f, 0.34f);
    const auto v = toMetallicRoughness(glm::vec3(0.0f), 1.0f, gold, 1.0f);
    EXPECT_FLOAT_EQ(v.metallic, 1.0f);
    EXPECT_NEAR(glm::length(v.baseColor - gold), 0.0f, 1e-5f);
    EXPECT_FLOAT_EQ(v.roughness, 0.0f);
}

TEST(SpecularGlossiness, StaysInRangeOnExtremes) {
    for (float d : {0.0f, 1.0f})
        for (float s : {0.0f, 0.02f, 0.04f, 0.5f, 1.0f}) {
            const auto v = toMetallicRoughness(glm::vec3(d), 1.0f, glm::vec3(s), 0.5f);
            EXPECT_TRUE(v.metallic >= 0.0f && v.metallic <= 1.0f) << d << " " << s;
            for (int c = 0; c < 3; ++c) EXPECT_TRUE(v.baseColor[c] >= 0.0f && v.baseColor[c] <= 1.0f);
        }
}

// Metallic-roughness materials sent through specular-glossiness and back: exact at metallic 0 and 1;
// in between the brightness-based solve is an approximation, bounded here by what it measured.
TEST(SpecularGlossiness, RoundTripOfMetallicRoughness) {
    float worstMetallic = 0.0f, worstBase = 0.0f;
    for (float m : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f})
        for (const glm::vec3& base :
             {glm::vec3(0.8f, 0.2f, 0.1f), glm::vec3(0.5f), glm::vec3(0.1f, 0.6f, 0.9f)}) {
            glm::vec3 diffuse, specular;
            toSpecularGlossiness(base, m, diffuse, specular);
            const auto v = toMetallicRoughness(diffuse, 1.0f, specular, 0.5f);
            if (m == 0.0f || m == 1.0f) {
                EXPECT_NEAR(v.metallic, m, 1e-5f);
                EXPECT_NEAR(glm::length(v.baseColor - base), 0.0f, 1e-4f) << "metallic " << m;
            }
            worstMetallic = std::max(worstMetallic, std::abs(v.metallic - m));
            worstBase = std::max(worstBase, glm::length(v.baseColor - base));
        }
    std::printf("round trip: worst metallic error %.3f, worst base color error %.3f\n", worstMetallic,
                worstBase);
    // Measured: 0.009 and 0.007.
    EXPECT_LE(worstMetallic, 0.02f);
    EXPECT_LE(worstBase, 0.02f);
}

// SpecGlossVsMetalRough: material 0 is the bottle in specular-glossiness, material 1 the same bottle
// authored in metallic-roughness over the same UVs. The converted textures against the authored ones.
TEST(SpecularGlossiness, SpecGlossVsMetalRoughAgainstTheAuthoredBottle) {
    const auto file = std::filesystem::path(NACRE_SHARED_ASSETS) / "gltf" / "SpecGlossVsMetalRough" / "glTF" /
                      "SpecGlossVsMetalRough.gltf";
    if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file;
    const Scene scene = loadGltf(file);
    const Material &converted = scene.materials.at(0), &authored = scene.materials.at(1);
    ASSERT_TRUE(converted.specularGlossiness.has_value());
    ASSERT_NE(converted.baseColorTexture.texture, authored.baseColorTexture.texture);
    ASSERT_FALSE(authored.specularGlossiness.has_value());
    auto image = [&](const TextureRef& ref) -> const Image& {
        return scene.images.at(
            static_cast<std::size_t>(scene.textures.at(static_cast<std::size_t>(ref.texture)).image));
    };
    const Image &baseA = image(converted.baseColorTexture), &baseB = image(authored.baseColorTexture);
    const Image &mrA = image(converted.metallicRoughnessTexture),
                &mrB = image(authored.metallicRoughnessTexture);
    ASSERT_EQ(baseA.width, baseB.width);
    ASSERT_EQ(mrA.width, mrB.width);
    // Per channel, in 8-bit codes: the mean and the 99th percentile of |converted - authored|.
    auto stats = [](const Image& a, const Image& b, int channel, double& mean, int& p99) {
        std::vector<int> d;
        for (std::size_t i = static_cast<std::size_t>(channel); i < a.rgba.size(); i += 4)
            d.push_back(std::abs(int(a.rgba[i]) - int(b.rgba[i])));
        double sum = 0;
        for (int v : d) sum += v;
        mean = sum / static_cast<double>(d.size());
        std::nth_element(d.begin(), d.begin() + long(d.size() * 99 / 100), d.end());
        p99 = d[d.size() * 99 / 100];
    };
    double mean[5];
    int p99[5];
    stats(baseA, baseB, 0, mean[0], p99[0]);
    stats(baseA, baseB, 1, mean[1], p99[1]);
    stats(baseA, baseB, 2, mean[2], p99[2]);
    stats(mrA, mrB, 1, mean[3], p99[3]); // roughness
    stats(mrA, mrB, 2, mean[4], p99[4]); // metallic
    std::printf(
        "SpecGlossVsMetalRough, converted vs authored (8-bit codes, mean / 99th pct): base R %.2f/%d, "
        "G %.2f/%d, B %.2f/%d, roughness %.2f/%d, metallic %.2f/%d\n",
        mean[0], p99[0], mean[1], p99[1], mean[2], p99[2], mean[3], p99[3], mean[4], p99[4]);
    // Measured: base color and roughness identical on every texel; metallic 1.76 codes on average, 49
    // at the 99th percentile (where the bottle's metallic is partial, the brightness-based solve
    // differs from the authored value). The bounds keep a margin over those figures.
    const double meanBound[5] = {0.5, 0.5, 0.5, 0.5, 2.5};
    const int p99Bound[5] = {1, 1, 1, 1, 60};
    for (int c = 0; c < 5; ++c) {
        EXPECT_LE(mean[c], meanBound[c]) << "channel " << c;
        EXPECT_LE(p99[c], p99Bound[c]) << "channel " << c;
    }
    std::size_t over = 0;
    for (std::size_t i = 2; i < mrA.rgba.size(); i += 4)
        over += std::abs(int(mrA.rgba[i]) - int(mrB.rgba[i])) > 8;
    std::printf("metallic more than 8 codes off on %.2f %% of the texels\n",
                100.0 * double(over) / double(mrA.rgba.size() / 4));
}

} // namespace
} // namespace nacre::scene
