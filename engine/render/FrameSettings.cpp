#include "render/FrameSettings.h"

#include <utility>

namespace nacre::render {

std::optional<Aov> parseAov(const std::string& name) {
    static const std::pair<const char*, Aov> names[] = {{"position", Aov::Position},
                                                        {"normal", Aov::Normal},
                                                        {"albedo", Aov::Albedo},
                                                        {"roughness", Aov::Roughness},
                                                        {"metallic", Aov::Metallic},
                                                        {"depth", Aov::Depth},
                                                        {"emissive", Aov::Emissive},
                                                        {"light-count", Aov::LightCount},
                                                        {"clearcoat", Aov::Clearcoat},
                                                        {"clearcoat-normal", Aov::ClearcoatNormal},
                                                        {"sheen", Aov::Sheen},
                                                        {"sheen-roughness", Aov::SheenRoughness},
                                                        {"anisotropy", Aov::Anisotropy},
                                                        {"anisotropy-direction", Aov::AnisotropyDirection},
                                                        {"iridescence", Aov::Iridescence},
                                                        {"node", Aov::Node},
                                                        {"material", Aov::Material}};
    for (const auto& [text, aov] : names)
        if (name == text) return aov;
    return std::nullopt;
}

std::optional<LightCulling> parseLightCulling(const std::string& name) {
    if (name == "auto") return LightCulling::Auto;
    if (name == "tiled") return LightCulling::Tiled;
    if (name == "none") return LightCulling::None;
    if (name == "volumes") return LightCulling::Volumes;
    return std::nullopt;
}

std::optional<Tonemap> parseTonemap(const std::string& name) {
    if (name == "neutral") return Tonemap::PbrNeutral;
    if (name == "aces") return Tonemap::Aces;
    if (name == "none") return Tonemap::None;
    return std::nullopt;
}

} // namespace nacre::render
