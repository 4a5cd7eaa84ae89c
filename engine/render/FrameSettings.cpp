#include "render/FrameSettings.h"

namespace nacre::render {

namespace {
// In render::Aov's order: AOV_NAMES[int(aov)] is its name.
constexpr const char* AOV_NAMES[] = {"position",    "normal",
                                     "albedo",      "roughness",
                                     "metallic",    "depth",
                                     "emissive",    "light-count",
                                     "clearcoat",   "clearcoat-normal",
                                     "sheen",       "sheen-roughness",
                                     "anisotropy",  "anisotropy-direction",
                                     "iridescence", "node",
                                     "material"};
static_assert(sizeof(AOV_NAMES) / sizeof(AOV_NAMES[0]) == AOV_COUNT, "one name per render::Aov");
} // namespace

std::optional<Aov> parseAov(const std::string& name) {
    for (int aov = 0; aov < AOV_COUNT; ++aov)
        if (name == AOV_NAMES[aov]) return static_cast<Aov>(aov);
    return std::nullopt;
}

const char* aovName(Aov aov) {
    return AOV_NAMES[static_cast<int>(aov)];
}

std::optional<LightCulling> parseLightCulling(const std::string& name) {
    if (name == "auto") return LightCulling::Auto;
    if (name == "tiled") return LightCulling::Tiled;
    if (name == "none") return LightCulling::None;
    if (name == "volumes") return LightCulling::Volumes;
    return std::nullopt;
}

std::optional<PostAa> parsePostAa(const std::string& name) {
    if (name == "none") return PostAa::None;
    if (name == "fxaa") return PostAa::Fxaa;
    return std::nullopt;
}

std::optional<Tonemap> parseTonemap(const std::string& name) {
    if (name == "neutral") return Tonemap::PbrNeutral;
    if (name == "aces") return Tonemap::Aces;
    if (name == "none") return Tonemap::None;
    return std::nullopt;
}

} // namespace nacre::render
