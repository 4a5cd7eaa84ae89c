// Which materials carry their metallic-roughness map in the alpha of their base color and normal
// maps, and the packed pixels (engine/render/MetallicRoughnessInAlpha.h), with no GL context. That the
// packed frame renders the same image is checked by the sample-model comparisons (SampleModelsGLTest).
#include "render/MetallicRoughnessInAlpha.h"

#include "support/TestNames.h"

#include <cctype>
#include <functional>
#include <gtest/gtest.h>
#include <stdexcept>
#include <string>

namespace nacre::render {
namespace {

scene::Image image(int width, int height, std::uint8_t seed) {
    scene::Image result;
    result.name = "image" + std::to_string(seed);
    result.width = width;
    result.height = height;
    result.rgba.resize(static_cast<std::size_t>(width * height * 4));
    for (std::size_t i = 0; i < result.rgba.size(); ++i)
        result.rgba[i] = static_cast<std::uint8_t>(seed + 7 * i);
    return result;
}

// Three 4x2 images, one texture each, and an OPAQUE material mapping them as base color (0),
// metallic-roughness (1) and normal (2): the case that qualifies.
struct Fixture {
    scene::Scene scene;
    scene::Material material;
    Fixture() {
        for (int i = 0; i < 3; ++i) {
            scene.images.push_back(image(4, 2, static_cast<std::uint8_t>(10 * i)));
            scene.textures.push_back({i, -1});
        }
        scene.samplers.push_back({});
        material.baseColorTexture.texture = 0;
        material.metallicRoughnessTexture.texture = 1;
        material.normalTexture.texture = 2;
    }
};

struct Case {
    const char* name;
    std::function<void(Fixture&)> change;
    bool qualifies;
};

const Case CASES[] = {
    {"opaque, three maps alike", [](Fixture&) {}, true},
    {"alpha mask", [](Fixture& f) { f.material.alphaMode = scene::AlphaMode::Mask; }, false},
    {"alpha blend", [](Fixture& f) { f.material.alphaMode = scene::AlphaMode::Blend; }, false},
    {"no base color map", [](Fixture& f) { f.material.baseColorTexture.texture = -1; }, false},
    {"no metallic-roughness map", [](Fixture& f) { f.material.metallicRoughnessTexture.texture = -1; },
     false},
    {"no normal map", [](Fixture& f) { f.material.normalTexture.texture = -1; }, false},
    {"a texture without an image", [](Fixture& f) { f.scene.textures[1].image = -1; }, false},
    {"normal map of another size", [](Fixture& f) { f.scene.images[2] = image(8, 4, 3); }, false},
    {"another sampler", [](Fixture& f) { f.scene.textures[2].sampler = 0; }, false},
    {"another TEXCOORD set", [](Fixture& f) { f.material.metallicRoughnessTexture.texCoord = 1; }, false},
    {"a transform on one map only",
     [](Fixture& f) { f.material.normalTexture.transform = scene::TextureTransform{}; }, false},
    {"the same transform on all three",
     [](Fixture& f) {
         scene::TextureTransform transform;
         transform.scale = {2.0f, 3.0f};
         f.material.baseColorTexture.transform = f.material.metallicRoughnessTexture.transform =
             f.material.normalTexture.transform = transform;
     },
     true},
    {"a transform that moves one map's TEXCOORD set",
     [](Fixture& f) {
         scene::TextureTransform transform;
         transform.texCoord = 1;
         f.material.baseColorTexture.transform = f.material.metallicRoughnessTexture.transform =
             scene::TextureTransform{};
         f.material.normalTexture.transform = transform;
     },
     false},
    {"one image for all three maps",
     [](Fixture& f) { f.scene.textures[1].image = f.scene.textures[2].image = 0; }, true},
};

class MetallicRoughnessInAlphaTest : public testing::TestWithParam<Case> {};

TEST_P(MetallicRoughnessInAlphaTest, Qualifies) {
    Fixture fixture;
    GetParam().change(fixture);
    EXPECT_EQ(canCarryMetallicRoughnessInAlpha(fixture.scene, fixture.material), GetParam().qualifies);
}

INSTANTIATE_TEST_SUITE_P(Cases, MetallicRoughnessInAlphaTest, testing::ValuesIn(CASES),
                         [](const testing::TestParamInfo<Case>& param) {
                             return nacre::test::testNameOf(param.param.name);
                         });

TEST(WithAlphaFrom, KeepsTheColorAndTakesTheSourceChannel) {
    const scene::Image color = image(3, 2, 1), source = image(3, 2, 100);
    for (int channel = 0; channel < 4; ++channel) {
        const auto packed = withAlphaFrom(color, source, channel);
        ASSERT_EQ(packed.size(), color.rgba.size());
        for (std::size_t i = 0; i < packed.size(); i += 4) {
            EXPECT_EQ(packed[i], color.rgba[i]);
            EXPECT_EQ(packed[i + 1], color.rgba[i + 1]);
            EXPECT_EQ(packed[i + 2], color.rgba[i + 2]);
            EXPECT_EQ(packed[i + 3], source.rgba[i + static_cast<std::size_t>(channel)])
                << "channel " << channel;
        }
    }
}

TEST(WithAlphaFrom, RefusesImagesOfDifferentSizesAndBadChannels) {
    EXPECT_THROW(withAlphaFrom(image(3, 2, 1), image(2, 3, 1), 1), std::invalid_argument);
    EXPECT_THROW(withAlphaFrom(image(3, 2, 1), image(3, 2, 1), 4), std::invalid_argument);
    scene::Image undecoded = image(3, 2, 1);
    undecoded.rgba.clear();
    EXPECT_THROW(withAlphaFrom(image(3, 2, 1), undecoded, 1), std::invalid_argument);
}

} // namespace
} // namespace nacre::render
