// Animations (engine/scene/Animation.h): the three interpolations against values computed here another
// way (CUBICSPLINE as a cubic Bezier curve by de Casteljau, LINEAR rotations by glm::slerp), clamping
// outside the keys, the short arc, and the Khronos InterpolationTest model's nine animations at
// several times, its keyframes read straight from its .bin, not through the loader.
#include "scene/Animation.h"

#include "GltfWriter.h"
#include "scene/Gltf.h"
#include "scene/Scene.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>
#include <iterator>
#include <nlohmann/json.hpp>
#include <vector>

namespace nacre::test {
namespace {

using scene::AnimationSampler;
using scene::Interpolation;

const std::filesystem::path MODELS = std::filesystem::path(NACRE_SHARED_ASSETS) / "gltf";

// The keys are floats in files; sampling in double from them must agree with double arithmetic on the
// same numbers to a few ulps.
constexpr double TOLERANCE = 1e-12;

AnimationSampler sampler(Interpolation interpolation, std::vector<double> times, std::vector<double> values,
                         int components) {
    AnimationSampler s;
    s.interpolation = interpolation;
    s.times = std::move(times);
    s.values = std::move(values);
    s.components = components;
    return s;
}

// The cubic Hermite segment of Appendix C written as a cubic Bezier curve: control points v_k,
// v_k + b_k t_d / 3, v_k+1 - a_k+1 t_d / 3, v_k+1, evaluated by de Casteljau's construction.
double bezierSegment(double v0, double out0, double in1, double v1, double interval, double s) {
    const double p[4] = {v0, v0 + out0 * interval / 3.0, v1 - in1 * interval / 3.0, v1};
    const auto lerp = [](double a, double b, double t) { return a + (b - a) * t; };
    const double q0 = lerp(p[0], p[1], s), q1 = lerp(p[1], p[2], s), q2 = lerp(p[2], p[3], s);
    return lerp(lerp(q0, q1, s), lerp(q1, q2, s), s);
}

TEST(AnimationTest, StepHoldsEachKeyUntilTheNext) {
    const auto s = sampler(Interpolation::Step, {0.0, 1.0, 3.0}, {10.0, 20.0, 30.0}, 1);
    const std::pair<double, double> cases[] = {{-1.0, 10.0}, {0.0, 10.0}, {0.999, 10.0}, {1.0, 20.0},
                                               {2.5, 20.0},  {3.0, 30.0}, {9.0, 30.0}};
    for (const auto& [time, expected] : cases)
        EXPECT_EQ(scene::sampleAnimation(s, time, false)[0], expected) << "t = " << time;
}

TEST(AnimationTest, LinearInterpolatesAndClampsOutsideTheKeys) {
    const auto s =
        sampler(Interpolation::Linear, {1.0, 2.0, 4.0}, {0.0, 0.0, 0.0, 2.0, -4.0, 8.0, 4.0, 0.0, 0.0}, 3);
    const struct {
        double time;
        glm::dvec3 expected;
    } cases[] = {{0.0, {0, 0, 0}},  {1.0, {0, 0, 0}}, {1.5, {1, -2, 4}}, {2.0, {2, -4, 8}},
                 {3.0, {3, -2, 4}}, {4.0, {4, 0, 0}}, {100.0, {4, 0, 0}}};
    for (const auto& c : cases) {
        const auto v = scene::sampleAnimation(s, c.time, false);
        ASSERT_EQ(v.size(), 3u);
        for (int i = 0; i < 3; ++i)
            EXPECT_NEAR(v[static_cast<std::size_t>(i)], c.expected[i], TOLERANCE) << c.time;
    }
}

TEST(AnimationTest, LinearRotationsSlerpAlongTheShortArc) {
    // 0 and 170 degrees about +Z, the second key stored as -q (the same rotation): the short way from
    // the first to the second is +170 degrees through +85, not -190 through -95.
    const glm::dquat a = glm::angleAxis(0.0, glm::dvec3(0, 0, 1));
    const glm::dquat b = -glm::angleAxis(glm::radians(170.0), glm::dvec3(0, 0, 1));
    const auto s = sampler(Interpolation::Linear, {0.0, 1.0}, {a.x, a.y, a.z, a.w, b.x, b.y, b.z, b.w}, 4);
    for (const double t : {0.1, 0.25, 0.5, 0.9}) {
        const auto v = scene::sampleAnimation(s, t, true);
        const glm::dquat got(v[3], v[0], v[1], v[2]);
        const glm::dquat expected = glm::slerp(a, b, t); // glm's slerp also takes the short arc
        EXPECT_NEAR(std::abs(glm::dot(got, expected)), 1.0, 1e-12) << t;
        EXPECT_NEAR(glm::length(got), 1.0, 1e-14);
        EXPECT_NEAR(glm::degrees(glm::angle(got)), 170.0 * t, 1e-9) << t;
    }
}

TEST(AnimationTest, NearlyEqualRotationsStayFinite) {
    // slerp's 1 / sin(theta) at theta ~ 0: the fallback keeps the result finite and unit.
    const glm::dquat a(1.0, 0.0, 0.0, 0.0);
    const glm::dquat b = glm::normalize(glm::dquat(1.0, 1e-12, 0.0, 0.0));
    const auto s = sampler(Interpolation::Linear, {0.0, 1.0}, {a.x, a.y, a.z, a.w, b.x, b.y, b.z, b.w}, 4);
    const auto v = scene::sampleAnimation(s, 0.5, true);
    for (double c : v) EXPECT_TRUE(std::isfinite(c));
    EXPECT_NEAR(v[0], 0.5e-12, 1e-18);
    EXPECT_NEAR(v[3], 1.0, 1e-15);
}

TEST(AnimationTest, CubicSplineIsTheBezierCurveOfItsTangentsTimesTheInterval) {
    // Two components; keys at 0, 0.5 and 2 s (intervals of 0.5 and 1.5 s scale the tangents differently).
    const std::vector<double> times = {0.0, 0.5, 2.0};
    // Per key: in-tangent (2), value (2), out-tangent (2).
    const std::vector<double> values = {9, 9, 1, -1, 4, 2, -3, 5, 2, 3, 0.5, -2, 7, 1, -1, 0, 9, 9};
    const auto s = sampler(Interpolation::CubicSpline, times, values, 2);
    const auto key = [&](std::size_t k, int part, int c) {
        return values[(k * 3 + static_cast<std::size_t>(part)) * 2 + static_cast<std::size_t>(c)];
    };
    for (const double t : {0.0, 0.1, 0.25, 0.5, 0.7, 1.25, 1.9, 2.0}) {
        const auto v = scene::sampleAnimation(s, t, false);
        const std::size_t k = t < 0.5 ? 0 : 1;
        const double interval = times[k + 1] - times[k];
        const double u = std::min((t - times[k]) / interval, 1.0);
        for (int c = 0; c < 2; ++c)
            EXPECT_NEAR(
                v[static_cast<std::size_t>(c)],
                bezierSegment(key(k, 1, c), key(k, 2, c), key(k + 1, 0, c), key(k + 1, 1, c), interval, u),
                1e-12)
                << "t = " << t << ", component " << c;
    }
    // Clamped to the first and last values (not their tangents).
    EXPECT_EQ(scene::sampleAnimation(s, -1.0, false), (std::vector<double>{1, -1}));
    EXPECT_EQ(scene::sampleAnimation(s, 5.0, false), (std::vector<double>{-1, 0}));
}

TEST(AnimationTest, ASingleKeyIsConstant) {
    for (const auto interpolation :
         {Interpolation::Step, Interpolation::Linear, Interpolation::CubicSpline}) {
        const bool cubic = interpolation == Interpolation::CubicSpline;
        const auto s =
            sampler(interpolation, {2.0}, cubic ? std::vector<double>{5, 3, 5} : std::vector<double>{3}, 1);
        for (const double t : {0.0, 2.0, 7.0}) EXPECT_EQ(scene::sampleAnimation(s, t, false)[0], 3.0);
    }
}

TEST(AnimationTest, SelectionByIndexNameOrAll) {
    scene::Scene scene;
    scene.sourcePath = "walk.gltf";
    scene.animations.resize(2);
    scene.animations[0].name = "idle";
    scene.animations[1].name = "walk";
    EXPECT_TRUE(scene::parseAnimationSelection(scene, "all").all);
    EXPECT_EQ(scene::parseAnimationSelection(scene, "walk").index, 1);
    EXPECT_EQ(scene::parseAnimationSelection(scene, "0").index, 0);
    try {
        scene::parseAnimationSelection(scene, "run");
        FAIL() << "no throw";
    } catch (const std::invalid_argument& error) {
        EXPECT_STREQ(error.what(), "no animation \"run\" in walk.gltf: it has 0 \"idle\", 1 \"walk\"");
    }
    EXPECT_THROW(scene::parseAnimationSelection(scene, "2"), std::invalid_argument);
}

// ---- InterpolationTest: the loader and the sampler against keyframes read from the .bin here ---------

struct Keyframes {
    std::string interpolation;
    std::string path;
    int node = -1;
    std::vector<double> times;
    std::vector<double> values;
    int components = 0;
};

std::vector<float> readFloatAccessor(const nlohmann::json& document, const std::vector<char>& bin,
                                     int index) {
    const auto& accessor = document["accessors"][static_cast<std::size_t>(index)];
    EXPECT_EQ(accessor["componentType"], 5126) << "the test reads FLOAT accessors only";
    const auto& view = document["bufferViews"][accessor["bufferView"].get<std::size_t>()];
    const std::size_t components = accessor["type"] == "SCALAR" ? 1 : accessor["type"] == "VEC3" ? 3 : 4;
    const std::size_t count = accessor["count"].get<std::size_t>() * components;
    const std::size_t offset = view.value("byteOffset", 0u) + accessor.value("byteOffset", 0u);
    std::vector<float> values(count);
    std::memcpy(values.data(), bin.data() + offset, count * sizeof(float));
    return values;
}

std::vector<Keyframes> interpolationTestKeyframes() {
    const auto folder = MODELS / "InterpolationTest" / "glTF";
    std::ifstream json(folder / "InterpolationTest.gltf");
    const nlohmann::json document = nlohmann::json::parse(json);
    std::ifstream binFile(folder / "interpolation.bin", std::ios::binary);
    const std::vector<char> bin((std::istreambuf_iterator<char>(binFile)), std::istreambuf_iterator<char>());
    std::vector<Keyframes> all;
    for (const auto& animation : document["animations"]) {
        const auto& channel = animation["channels"][0];
        const auto& samplerJson = animation["samplers"][channel["sampler"].get<std::size_t>()];
        Keyframes k;
        k.interpolation = samplerJson["interpolation"];
        k.path = channel["target"]["path"];
        k.node = channel["target"]["node"];
        for (float t : readFloatAccessor(document, bin, samplerJson["input"])) k.times.push_back(t);
        for (float v : readFloatAccessor(document, bin, samplerJson["output"])) k.values.push_back(v);
        k.components = k.path == "rotation" ? 4 : 3;
        all.push_back(std::move(k));
    }
    return all;
}

// The value at `time` computed from the keys here: STEP and LINEAR directly (rotations by glm::slerp),
// CUBICSPLINE by bezierSegment (rotations normalized after, as Appendix C says).
std::vector<double> expectedValue(const Keyframes& k, double time) {
    const std::size_t n = static_cast<std::size_t>(k.components);
    const bool cubic = k.interpolation == "CUBICSPLINE";
    const auto value = [&](std::size_t key, std::size_t part, std::size_t c) {
        return k.values[((cubic ? key * 3 + part : key) * n) + c];
    };
    const std::size_t last = k.times.size() - 1;
    std::size_t key = 0;
    while (key + 1 <= last && k.times[key + 1] <= time) ++key;
    std::vector<double> v(n);
    if (time <= k.times.front() || key == last || k.interpolation == "STEP") {
        const std::size_t held = time <= k.times.front() ? 0 : key;
        for (std::size_t c = 0; c < n; ++c) v[c] = value(held, 1, c);
        return v;
    }
    const double interval = k.times[key + 1] - k.times[key];
    const double s = (time - k.times[key]) / interval;
    if (cubic) {
        for (std::size_t c = 0; c < n; ++c)
            v[c] = bezierSegment(value(key, 1, c), value(key, 2, c), value(key + 1, 0, c),
                                 value(key + 1, 1, c), interval, s);
        if (n == 4) {
            double length = 0.0;
            for (double x : v) length += x * x;
            for (double& x : v) x /= std::sqrt(length);
        }
        return v;
    }
    if (n == 4) {
        const glm::dquat a(value(key, 1, 3), value(key, 1, 0), value(key, 1, 1), value(key, 1, 2));
        const glm::dquat b(value(key + 1, 1, 3), value(key + 1, 1, 0), value(key + 1, 1, 1),
                           value(key + 1, 1, 2));
        const glm::dquat q = glm::slerp(a, b, s);
        return {q.x, q.y, q.z, q.w};
    }
    for (std::size_t c = 0; c < n; ++c)
        v[c] = value(key, 1, c) + s * (value(key + 1, 1, c) - value(key, 1, c));
    return v;
}

TEST(AnimationTest, InterpolationTestModelAtManyTimes) {
    const auto keyframes = interpolationTestKeyframes();
    ASSERT_EQ(keyframes.size(), 9u);
    scene::Scene model = scene::loadGltf(MODELS / "InterpolationTest" / "glTF" / "InterpolationTest.gltf");
    ASSERT_EQ(model.animations.size(), 9u);
    // Before the first key, on keys, between them (each interval's quarter and half), after the last.
    std::vector<double> times = {-0.5};
    for (std::size_t k = 0; k + 1 < keyframes[0].times.size(); ++k) {
        const double a = keyframes[0].times[k], b = keyframes[0].times[k + 1];
        times.insert(times.end(), {a, a + 0.25 * (b - a), a + 0.5 * (b - a), a + 0.9 * (b - a)});
    }
    times.insert(times.end(), {keyframes[0].times.back(), keyframes[0].times.back() + 1.0});
    for (std::size_t a = 0; a < keyframes.size(); ++a) {
        const Keyframes& k = keyframes[a];
        const scene::Animation& animation = model.animations[a];
        ASSERT_EQ(animation.channels.size(), 1u);
        EXPECT_EQ(animation.channels[0].node, k.node);
        for (const double time : times) {
            // Through applyAnimations: the node's own property, as the renderer will read it.
            scene::applyAnimations(model, {false, static_cast<int>(a)}, time);
            const scene::Node& node = model.nodes[static_cast<std::size_t>(k.node)];
            std::vector<double> got;
            if (k.path == "translation") got = {node.translation.x, node.translation.y, node.translation.z};
            if (k.path == "scale") got = {node.scale.x, node.scale.y, node.scale.z};
            if (k.path == "rotation")
                got = {node.rotation.x, node.rotation.y, node.rotation.z, node.rotation.w};
            // A node's rotation is a unit quaternion: the float keys' own lengths differ from 1 by rounding.
            auto expected = expectedValue(k, time);
            if (expected.size() == 4) {
                double length = 0.0;
                for (double x : expected) length += x * x;
                for (double& x : expected) x /= std::sqrt(length);
            }
            ASSERT_EQ(got.size(), expected.size()) << animation.name;
            // q and -q are one rotation; the keys of this model never need the flip.
            for (std::size_t c = 0; c < got.size(); ++c)
                EXPECT_NEAR(got[c], expected[c], 1e-9)
                    << animation.name << " at t = " << time << ", component " << c;
        }
    }
}

TEST(AnimationTest, AnimatedNodesRecomposeTheirLocalMatrix) {
    scene::Scene model = scene::loadGltf(MODELS / "InterpolationTest" / "glTF" / "InterpolationTest.gltf");
    scene::applyAnimations(model, {}, 1.7);
    for (const scene::Node& node : model.nodes) {
        const glm::dmat4 expected = glm::translate(glm::dmat4(1.0), node.translation) *
                                    glm::mat4_cast(node.rotation) * glm::scale(glm::dmat4(1.0), node.scale);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) EXPECT_NEAR(node.local[c][r], expected[c][r], 1e-12) << node.name;
    }
}

} // namespace
} // namespace nacre::test
