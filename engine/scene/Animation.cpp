#include "scene/Animation.h"

#include "scene/Scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nacre::scene {
namespace {

// Below this angle between two unit quaternions slerp's sin(theta) in the denominator loses its
// digits; normalized linear interpolation equals slerp there to within theta^2 / 8 (about 1e-13).
constexpr double SLERP_MIN_ANGLE = 1e-6;

std::span<const double> keyValue(const AnimationSampler& sampler, std::size_t key, int part) {
    // CUBICSPLINE keys are (in-tangent, value, out-tangent): part 0, 1, 2. Other keys are one value.
    const auto n = static_cast<std::size_t>(sampler.components);
    const std::size_t stride = sampler.interpolation == Interpolation::CubicSpline ? 3 : 1;
    const std::size_t offset = (key * stride + (stride == 3 ? static_cast<std::size_t>(part) : 0)) * n;
    return std::span<const double>(sampler.values).subspan(offset, n);
}

std::vector<double> normalized(std::vector<double> q) {
    double length = 0.0;
    for (double c : q) length += c * c;
    length = std::sqrt(length);
    if (length > 0.0 && std::isfinite(length))
        for (double& c : q) c /= length;
    return q;
}

// Appendix C's spherical linear interpolation along the short arc.
std::vector<double> slerp(std::span<const double> a, std::span<const double> b, double s) {
    double dot = 0.0;
    for (std::size_t i = 0; i < 4; ++i) dot += a[i] * b[i];
    const double sign = dot < 0.0 ? -1.0 : 1.0; // q and -q are one rotation: take the short way
    dot = std::min(std::abs(dot), 1.0);
    const double theta = std::acos(dot);
    double wa = 1.0 - s, wb = s;
    if (theta > SLERP_MIN_ANGLE) {
        const double sinTheta = std::sin(theta);
        wa = std::sin((1.0 - s) * theta) / sinTheta;
        wb = std::sin(s * theta) / sinTheta;
    }
    std::vector<double> q(4);
    for (std::size_t i = 0; i < 4; ++i) q[i] = wa * a[i] + wb * sign * b[i];
    return normalized(std::move(q)); // exact slerp keeps unit length; this only removes rounding
}

std::vector<double> valueOf(std::span<const double> v) {
    return std::vector<double>(v.begin(), v.end());
}

void setPath(Node& node, AnimationPath path, const std::vector<double>& v) {
    switch (path) {
    case AnimationPath::Translation:
        node.translation = glm::dvec3(v[0], v[1], v[2]);
        break;
    case AnimationPath::Rotation: {
        const glm::dquat q(v[3], v[0], v[1], v[2]); // glTF stores (x, y, z, w); glm takes w first
        const double length = glm::length(q);
        if (length > 0.0 && std::isfinite(length)) node.rotation = q / length;
        break;
    }
    case AnimationPath::Scale:
        node.scale = glm::dvec3(v[0], v[1], v[2]);
        break;
    case AnimationPath::Weights:
        node.weights = v;
        break;
    }
}

} // namespace

double Animation::start() const {
    double t = std::numeric_limits<double>::infinity();
    for (const auto& sampler : samplers)
        if (!sampler.times.empty()) t = std::min(t, sampler.times.front());
    return std::isfinite(t) ? t : 0.0;
}

double Animation::end() const {
    double t = -std::numeric_limits<double>::infinity();
    for (const auto& sampler : samplers)
        if (!sampler.times.empty()) t = std::max(t, sampler.times.back());
    return std::isfinite(t) ? t : 0.0;
}

std::vector<double> sampleAnimation(const AnimationSampler& sampler, double time, bool rotation) {
    const std::vector<double>& times = sampler.times;
    const std::size_t keys = times.size();
    if (keys == 0 || sampler.components <= 0) return {};
    // Clamped: the first key's value before it, the last key's after it (§3.11).
    if (!(time > times.front())) return valueOf(keyValue(sampler, 0, 1));
    if (time >= times.back()) return valueOf(keyValue(sampler, keys - 1, 1));
    // times[k] <= time < times[k + 1]
    const auto k =
        static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), time) - times.begin()) - 1;
    if (sampler.interpolation == Interpolation::Step) return valueOf(keyValue(sampler, k, 1));
    const double interval = times[k + 1] - times[k];
    const double s = (time - times[k]) / interval;
    const auto n = static_cast<std::size_t>(sampler.components);
    if (sampler.interpolation == Interpolation::Linear) {
        const auto a = keyValue(sampler, k, 1), b = keyValue(sampler, k + 1, 1);
        if (rotation && n == 4) return slerp(a, b, s);
        std::vector<double> v(n);
        for (std::size_t i = 0; i < n; ++i) v[i] = a[i] + s * (b[i] - a[i]);
        return v;
    }
    // CUBICSPLINE, Appendix C: the Hermite basis with the tangents scaled by the keyframe interval,
    // p(s) = (2s^3 - 3s^2 + 1) v_k + t_d (s^3 - 2s^2 + s) b_k + (-2s^3 + 3s^2) v_k+1 + t_d (s^3 - s^2) a_k+1,
    // b_k the out-tangent of key k and a_k+1 the in-tangent of key k + 1.
    const double s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    const auto v0 = keyValue(sampler, k, 1), b0 = keyValue(sampler, k, 2);
    const auto v1 = keyValue(sampler, k + 1, 1), a1 = keyValue(sampler, k + 1, 0);
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i)
        v[i] = h00 * v0[i] + interval * h10 * b0[i] + h01 * v1[i] + interval * h11 * a1[i];
    return rotation ? normalized(std::move(v)) : v;
}

void applyAnimations(Scene& scene, const AnimationSelection& selection, double time) {
    std::vector<bool> touched(scene.nodes.size(), false);
    for (std::size_t a = 0; a < scene.animations.size(); ++a) {
        if (!selection.all && static_cast<int>(a) != selection.index) continue;
        const Animation& animation = scene.animations[a];
        for (const AnimationChannel& channel : animation.channels) {
            const auto& sampler = animation.samplers.at(static_cast<std::size_t>(channel.sampler));
            Node& node = scene.nodes.at(static_cast<std::size_t>(channel.node));
            setPath(node, channel.path,
                    sampleAnimation(sampler, time, channel.path == AnimationPath::Rotation));
            touched[static_cast<std::size_t>(channel.node)] = true;
        }
    }
    for (std::size_t n = 0; n < scene.nodes.size(); ++n)
        if (touched[n] && !scene.nodes[n].hasMatrix) scene.nodes[n].composeLocal();
}

AnimationSelection parseAnimationSelection(const Scene& scene, const std::string& text) {
    if (text == "all") return {};
    const auto count = static_cast<int>(scene.animations.size());
    const auto list = [&] {
        std::string names;
        for (int a = 0; a < count; ++a)
            names += (a ? ", " : "") + std::to_string(a) +
                     (scene.animations[static_cast<std::size_t>(a)].name.empty()
                          ? std::string()
                          : " \"" + scene.animations[static_cast<std::size_t>(a)].name + "\"");
        return count == 0 ? std::string("it has none") : "it has " + names;
    };
    for (int a = 0; a < count; ++a)
        if (scene.animations[static_cast<std::size_t>(a)].name == text) return {false, a};
    if (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos && text.size() < 10) {
        const int index = std::stoi(text);
        if (index < count) return {false, index};
    }
    throw std::invalid_argument("no animation \"" + text + "\" in " +
                                (scene.sourcePath.empty() ? std::string("the scene") : scene.sourcePath) +
                                ": " + list());
}

} // namespace nacre::scene
