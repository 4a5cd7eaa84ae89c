#include "AnimationConverter.h"

#include <cmath>

namespace nacre::scene::gltf {
namespace {

std::optional<AnimationPath> pathNamed(const std::string& name) {
    if (name == "translation") return AnimationPath::Translation;
    if (name == "rotation") return AnimationPath::Rotation;
    if (name == "scale") return AnimationPath::Scale;
    if (name == "weights") return AnimationPath::Weights;
    return std::nullopt;
}

int componentsOf(AnimationPath path) {
    switch (path) {
    case AnimationPath::Translation:
    case AnimationPath::Scale:
        return 3;
    case AnimationPath::Rotation:
        return 4;
    case AnimationPath::Weights:
        return 1; // per target: SCALAR outputs, one per target per key
    }
    return 0;
}

Interpolation interpolationNamed(const std::string& name, const LoadContext& context,
                                 const std::string& where) {
    if (name.empty() || name == "LINEAR") return Interpolation::Linear;
    if (name == "STEP") return Interpolation::Step;
    if (name == "CUBICSPLINE") return Interpolation::CubicSpline;
    context.fail("unknown interpolation \"" + name + "\"", where + ".interpolation");
}

// The sampler's keyframe times: finite, and not decreasing (§3.11 asks strictly increasing; two equal
// times, a jump, are sampled as the later key from that time on).
std::vector<double> readTimes(const AccessorReader& reader, int accessor, const LoadContext& context,
                              const std::string& where) {
    const auto values = reader.readFloats(accessor, {1}, where + ".input");
    std::vector<double> times(values.begin(), values.end());
    for (std::size_t k = 0; k < times.size(); ++k) {
        if (!std::isfinite(times[k]))
            context.fail("keyframe time " + std::to_string(k) + " is not finite", where + ".input");
        if (k > 0 && times[k] < times[k - 1])
            context.fail("keyframe times decrease at key " + std::to_string(k), where + ".input");
    }
    return times;
}

} // namespace

std::vector<Animation> convertAnimations(const tinygltf::Model& model, const Scene& scene,
                                         const AccessorReader& reader, const LoadContext& context) {
    std::vector<Animation> animations;
    for (std::size_t a = 0; a < model.animations.size(); ++a) {
        const tinygltf::Animation& source = model.animations[a];
        const std::string where = at("animations", a);
        Animation animation;
        animation.name = source.name;
        // Samplers are read as channels use them: the components of a weights output depend on the node.
        std::vector<int> samplerComponents(source.samplers.size(), 0);
        std::vector<AnimationChannel> channels;
        for (std::size_t c = 0; c < source.channels.size(); ++c) {
            const tinygltf::AnimationChannel& channel = source.channels[c];
            const std::string place = where + "." + at("channels", c);
            if (channel.sampler < 0 || static_cast<std::size_t>(channel.sampler) >= source.samplers.size())
                context.fail("sampler index " + std::to_string(channel.sampler) + " out of range (" +
                                 std::to_string(source.samplers.size()) + " samplers)",
                             place + ".sampler");
            const auto path = pathNamed(channel.target_path);
            if (!path) {
                context.warn("animation path \"" + channel.target_path +
                                 "\" is not supported: channel ignored",
                             place + ".target.path");
                continue;
            }
            if (channel.target_node < 0) continue; // §3.11: no node (an extension targets something else)
            if (static_cast<std::size_t>(channel.target_node) >= scene.nodes.size())
                context.fail("node index " + std::to_string(channel.target_node) + " out of range",
                             place + ".target.node");
            const Node& node = scene.nodes[static_cast<std::size_t>(channel.target_node)];
            int components = componentsOf(*path);
            if (*path == AnimationPath::Weights) {
                const std::size_t targets =
                    node.mesh >= 0 ? scene.meshes[static_cast<std::size_t>(node.mesh)].weights.size() : 0;
                if (targets == 0) {
                    context.warn("weights animated on a node without morph targets: channel ignored",
                                 place + ".target");
                    continue;
                }
                components = static_cast<int>(targets);
            } else if (node.hasMatrix) {
                context.warn("the channel animates a node given by a matrix (§3.11 forbids it): ignored",
                             place + ".target");
                continue;
            }
            int& used = samplerComponents[static_cast<std::size_t>(channel.sampler)];
            if (used != 0 && used != components)
                context.fail("the sampler drives channels of different sizes", place + ".sampler");
            used = components;
            channels.push_back({channel.sampler, channel.target_node, *path});
        }
        // Every sampler is read (an unused one only to be checked); channels keep their sampler indices.
        for (std::size_t s = 0; s < source.samplers.size(); ++s) {
            const tinygltf::AnimationSampler& sampler = source.samplers[s];
            const std::string place = where + "." + at("samplers", s);
            AnimationSampler out;
            out.interpolation = interpolationNamed(sampler.interpolation, context, place);
            out.times = readTimes(reader, sampler.input, context, place);
            int outputComponents = 0;
            const auto values =
                reader.readFloats(sampler.output, {1, 3, 4}, place + ".output", &outputComponents);
            out.components = samplerComponents[s] != 0 ? samplerComponents[s] : outputComponents;
            // A weights channel reads SCALAR outputs, the others the path's vector type.
            const bool weights = samplerComponents[s] != 0 && outputComponents == 1;
            if (samplerComponents[s] != 0 && !weights && outputComponents != samplerComponents[s])
                context.fail("output accessor has " + std::to_string(outputComponents) +
                                 " components, the channel's path needs " +
                                 std::to_string(samplerComponents[s]),
                             place + ".output");
            const std::size_t perKey = static_cast<std::size_t>(out.components) *
                                       (out.interpolation == Interpolation::CubicSpline ? 3 : 1);
            if (values.size() != out.times.size() * perKey)
                context.fail("output has " + std::to_string(values.size()) + " values for " +
                                 std::to_string(out.times.size()) + " keys of " + std::to_string(perKey) +
                                 " values each",
                             place + ".output");
            for (std::size_t i = 0; i < values.size(); ++i)
                if (!std::isfinite(values[i]))
                    context.fail("output value " + std::to_string(i) + " is not finite", place + ".output");
            out.values.assign(values.begin(), values.end());
            animation.samplers.push_back(std::move(out));
        }
        animation.channels = std::move(channels);
        animations.push_back(std::move(animation));
    }
    return animations;
}

} // namespace nacre::scene::gltf
