#include "Outputs.h"

#include <cmath>
#include <limits>

namespace nacre::python {
namespace {

using render::Aov;

// The AOVs with one meaningful channel (the others repeat it, or are 0).
bool isScalar(Aov aov) {
    return aov == Aov::Roughness || aov == Aov::Metallic || aov == Aov::Depth || aov == Aov::SheenRoughness ||
           aov == Aov::Anisotropy || aov == Aov::Node || aov == Aov::Material;
}

} // namespace

std::optional<OutputKind> outputKind(const std::string& name) {
    if (name == "color") return OutputKind{name, OutputSource::Display, Aov::Position, 4, ElementType::UInt8};
    if (name == "radiance")
        return OutputKind{name, OutputSource::Radiance, Aov::Position, 4, ElementType::Float32};
    if (name == "instance") return OutputKind{name, OutputSource::Aov, Aov::Node, 1, ElementType::Int32};
    if (name == "material") return OutputKind{name, OutputSource::Aov, Aov::Material, 1, ElementType::Int32};
    if (name == "node") return std::nullopt; // the array is "instance" (the --aov is node)
    const std::optional<Aov> aov = render::parseAov(name);
    if (!aov) return std::nullopt;
    if (*aov == Aov::LightCount)
        return OutputKind{name, OutputSource::LightCount, *aov, 1, ElementType::Float32};
    return OutputKind{name, OutputSource::Aov, *aov, isScalar(*aov) ? 1 : 3, ElementType::Float32};
}

std::vector<std::string> outputNames() {
    std::vector<std::string> names = {"color", "radiance", "instance"};
    for (int aov = 0; aov < render::AOV_COUNT; ++aov)
        if (static_cast<Aov>(aov) != Aov::Node) names.push_back(render::aovName(static_cast<Aov>(aov)));
    return names;
}

void backgroundDepthToInfinity(float* depth, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i)
        if (depth[i] <= 0.0f) depth[i] = std::numeric_limits<float>::infinity();
}

void storeView(OutputArray& out, int index, const std::vector<std::uint8_t>* display,
               const std::vector<float>* values, int sourceChannels) {
    const std::size_t pixels = static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height);
    const std::size_t channels = static_cast<std::size_t>(out.kind.channels);
    const std::size_t base = static_cast<std::size_t>(index) * pixels * channels;
    switch (out.kind.type) {
    case ElementType::UInt8:
        std::copy(display->begin(), display->end(), out.u8.data.get() + base);
        return;
    case ElementType::Int32:
        // Exact: the AOV holds the index as a float (every index below 2^24), -1 on the background.
        for (std::size_t p = 0; p < pixels; ++p)
            out.i32.data[base + p] =
                static_cast<std::int32_t>((*values)[p * static_cast<std::size_t>(sourceChannels)]);
        return;
    case ElementType::Float32:
        break;
    }
    const bool depth = out.kind.source == OutputSource::Aov && out.kind.aov == Aov::Depth;
    for (std::size_t p = 0; p < pixels; ++p) {
        const float* texel = values->data() + p * static_cast<std::size_t>(sourceChannels);
        float* to = out.f32.data.get() + base + p * channels;
        if (depth) {
            // The background has no distance: +inf. Alpha 0 marks it in an RGBA image; read alone, its
            // R is the clear value 0, which no drawn surface has (it lies beyond the near plane).
            const bool covered = sourceChannels == 4 ? texel[3] > 0.0f : texel[0] > 0.0f;
            to[0] = covered ? texel[0] : std::numeric_limits<float>::infinity();
            continue;
        }
        for (std::size_t c = 0; c < channels; ++c) to[c] = texel[c];
    }
}

} // namespace nacre::python
