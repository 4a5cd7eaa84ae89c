#pragma once
// glTF animations (glTF 2.0 §3.11 and Appendix C): keyframe samplers and the channels that drive node
// properties with them, sampled in double.
//
// A sampler's times are strictly increasing seconds; its values are `components` numbers a key
// (translation and scale 3, rotation 4 as x, y, z, w, weights one per morph target). CUBICSPLINE keys
// hold three values each: in-tangent, value, out-tangent (Appendix C). Before the first key and after
// the last the value is the first and last key's ("clamp", §3.11).

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace nacre::scene {

struct Scene;

enum class Interpolation { Step, Linear, CubicSpline };
enum class AnimationPath { Translation, Rotation, Scale, Weights };

struct AnimationSampler {
    std::vector<double> times;  // input: seconds, strictly increasing, at least one
    std::vector<double> values; // output: times.size() * components (CUBICSPLINE: three times that)
    int components = 0;
    Interpolation interpolation = Interpolation::Linear;
};

struct AnimationChannel {
    int sampler = -1; // index into Animation::samplers
    int node = -1;
    AnimationPath path = AnimationPath::Translation;
};

struct Animation {
    std::string name;
    std::vector<AnimationSampler> samplers;
    std::vector<AnimationChannel> channels;
    double start() const; // the earliest key of its samplers
    double end() const;   // the latest
};

// The sampler's value at `time` (seconds), `components` numbers. LINEAR rotations are slerped along the
// short arc (the keys' quaternions q and -q are one rotation) and CUBICSPLINE ones normalized, as
// Appendix C says; every other path interpolates component-wise.
std::vector<double> sampleAnimation(const AnimationSampler& sampler, double time, bool rotation);

// Which of a scene's animations play: all of them (the default, as Filament's viewer plays them) or one.
struct AnimationSelection {
    bool all = true;
    int index = -1; // when !all
};

// Sets every channel of the selected animations at `time`: the nodes' translation, rotation, scale
// (their local matrices recomposed) and morph weights. Channels of one node and path in several
// animations are applied in file order: the last wins.
void applyAnimations(Scene& scene, const AnimationSelection& selection, double time);

// "2", "walk" or "all" -> the selection; throws std::invalid_argument naming the file's animations
// when no animation has that index or name.
AnimationSelection parseAnimationSelection(const Scene& scene, const std::string& text);

} // namespace nacre::scene
