// Skins and morph targets in the loader (gltf/SkinConverter.h, gltf/MeshConverter.cpp) and the posed
// bounds culling relies on (Scene.h: posedBounds): skins read with their joints and inverse bind
// matrices (identity by default), weights normalized with a warning, bad joint indices refused, morph
// targets and weights read, and every skinned or morphed vertex inside its instance's posed box.
#include "GltfWriter.h"
#include "scene/Animation.h"
#include "scene/Gltf.h"
#include "scene/Scene.h"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>
#include <random>

namespace nacre::test {
namespace {

// A strip of 2 quads along +X (x = 0, 1, 2), skinned to two joints: the vertices at x = 0 and 1 to the
// root joint, those at x = 2 to the second joint (node 2, at x = 1, a child of the root, node 1).
// `weights` overrides WEIGHTS_0 (default: one joint per vertex); `inverseBind`: write the accessor.
struct StripOptions {
    std::vector<float> weights;
    std::vector<std::uint8_t> joints;
    bool inverseBind = true;
    bool morph = false;
};

StripOptions withMorph() {
    StripOptions options;
    options.morph = true;
    return options;
}

GltfWriter skinnedStrip(const StripOptions& options = {}) {
    GltfWriter writer;
    const std::vector<float> positions = {0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0};
    std::vector<std::uint8_t> joints = options.joints;
    if (joints.empty()) joints = {0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0};
    std::vector<float> weights = options.weights;
    if (weights.empty())
        for (int v = 0; v < 6; ++v) weights.insert(weights.end(), {1, 0, 0, 0});
    Json primitive = {{"attributes",
                       {{"POSITION", writer.addFloats(positions, "VEC3")},
                        {"JOINTS_0", writer.addAccessor(writer.addView(joints), 5121, 6, "VEC4")},
                        {"WEIGHTS_0", writer.addFloats(weights, "VEC4")}}},
                      {"indices", writer.addIndices({0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4})}};
    if (options.morph)
        primitive["targets"] = Json::array(
            {{{"POSITION",
               writer.addFloats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3")}}});
    const int node = writer.addMeshNode(primitive);
    writer.document["nodes"][node]["skin"] = 0;
    writer.push("nodes", {{"name", "root"}, {"children", {2}}});
    writer.push("nodes", {{"name", "tip"}, {"translation", {1.0, 0.0, 0.0}}});
    writer.document["scenes"][0]["nodes"].push_back(1);
    Json skin = {{"joints", {1, 2}}};
    if (options.inverseBind) {
        // The bind pose: the root at the origin, the tip at x = 1.
        const std::vector<float> inverseBind = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0,  0, 0, 1,
                                                1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1};
        skin["inverseBindMatrices"] = writer.addAccessor(writer.addView(inverseBind), 5126, 2, "MAT4");
    }
    writer.push("skins", skin);
    return writer;
}

TEST(SkinTest, SkinJointsAndInverseBindMatrices) {
    const scene::Scene loaded = skinnedStrip().load(testFolder() / "strip.gltf");
    ASSERT_EQ(loaded.skins.size(), 1u);
    EXPECT_EQ(loaded.skins[0].joints, (std::vector<int>{1, 2}));
    EXPECT_EQ(loaded.skins[0].inverseBindMatrices[1][3], glm::dvec4(-1, 0, 0, 1));
    EXPECT_EQ(loaded.nodes[0].skin, 0);
    const scene::Primitive& primitive = loaded.meshes[0].primitives[0];
    ASSERT_EQ(primitive.influences.size(), 1u);
    EXPECT_EQ(primitive.influences[0].joints[2], glm::u16vec4(1, 0, 0, 0));
    EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
}

TEST(SkinTest, InverseBindMatricesDefaultToIdentity) {
    StripOptions options;
    options.inverseBind = false;
    const scene::Scene loaded = skinnedStrip(options).load(testFolder() / "strip.gltf");
    for (const glm::dmat4& m : loaded.skins[0].inverseBindMatrices) EXPECT_EQ(m, glm::dmat4(1.0));
}

TEST(SkinTest, WeightsNotSummingToOneAreNormalizedWithAWarning) {
    StripOptions options;
    for (int v = 0; v < 6; ++v) options.weights.insert(options.weights.end(), {0.5f, 0.25f, 0, 0});
    options.joints = std::vector<std::uint8_t>(24, 0);
    for (int v = 0; v < 6; ++v) options.joints[static_cast<std::size_t>(v * 4 + 1)] = 1;
    const scene::Scene loaded = skinnedStrip(options).load(testFolder() / "strip.gltf");
    const auto& weights = loaded.meshes[0].primitives[0].influences[0].weights;
    for (const glm::vec4& w : weights) {
        EXPECT_FLOAT_EQ(w.x, 2.0f / 3.0f);
        EXPECT_FLOAT_EQ(w.y, 1.0f / 3.0f);
    }
    ASSERT_EQ(loaded.warnings.size(), 1u);
    EXPECT_NE(loaded.warnings[0].find("the skin weights of 6 of 6 vertices do not sum to 1: normalized"),
              std::string::npos)
        << loaded.warnings[0];
}

TEST(SkinTest, AWeightedJointOutsideTheSkinIsRefused) {
    StripOptions options;
    options.joints = std::vector<std::uint8_t>(24, 0);
    options.joints[8] = 7; // vertex 2's first joint, weight 1
    const auto file = skinnedStrip(options).write(testFolder() / "strip.gltf");
    const std::string error = loadErrorOf(file);
    EXPECT_NE(error.find("JOINTS_0 value 7 at vertex 2 is not a joint of skin 0 (2 joints)"),
              std::string::npos)
        << error;
    EXPECT_NE(error.find("meshes[0].primitives[0].attributes.JOINTS_0"), std::string::npos) << error;
}

TEST(SkinTest, AnUnweightedJointOutsideTheSkinIsSetToZero) {
    StripOptions options;
    options.joints = std::vector<std::uint8_t>(24, 0);
    options.joints[9] = 200; // weight 0
    const scene::Scene loaded = skinnedStrip(options).load(testFolder() / "strip.gltf");
    EXPECT_EQ(loaded.meshes[0].primitives[0].influences[0].joints[2][1], 0);
}

TEST(SkinTest, MorphTargetsAndTheirDefaultWeights) {
    const scene::Scene loaded = skinnedStrip(withMorph()).load(testFolder() / "strip.gltf");
    const scene::Primitive& primitive = loaded.meshes[0].primitives[0];
    ASSERT_EQ(primitive.targets.size(), 1u);
    EXPECT_EQ(primitive.targets[0].positions[3], glm::vec3(0, 0, 1));
    EXPECT_EQ(primitive.targets[0].positionMax, glm::vec3(0, 0, 1));
    EXPECT_FLOAT_EQ(primitive.targets[0].maxDisplacement, 1.0f);
    EXPECT_EQ(loaded.meshes[0].weights, (std::vector<double>{0.0})); // absent: 0 (§3.7.2.2)
}

TEST(SkinTest, FlattenComposesSkinMatricesAndMorphWeights) {
    GltfWriter writer = skinnedStrip(withMorph());
    writer.document["nodes"][0]["weights"] = {0.25};
    writer.document["nodes"][2]["rotation"] = {0.0, 0.0, std::sin(0.25 * 3.141592653589793),
                                               std::cos(0.25 * 3.141592653589793)}; // 90 degrees about +Z
    const scene::Scene loaded = writer.load(testFolder() / "strip.gltf");
    const scene::FlatScene flat = scene::flatten(loaded, 0);
    ASSERT_EQ(flat.meshes.size(), 1u);
    const scene::MeshInstance& instance = flat.meshes[0];
    EXPECT_EQ(instance.morphWeights, (std::vector<double>{0.25}));
    ASSERT_EQ(instance.skinMatrices.size(), 2u);
    // The tip's skin matrix maps the bind-pose vertex (2, 0, 0) to the joint at (1, 0, 0) plus the
    // 90-degree turn of its offset: (1, 1, 0).
    const glm::dvec3 tip = glm::dvec3(instance.skinMatrices[1] * glm::dvec4(2, 0, 0, 1));
    EXPECT_NEAR(tip.x, 1.0, 1e-12);
    EXPECT_NEAR(tip.y, 1.0, 1e-12);
}

// Linear blend skinning of one vertex on the CPU, after its morph displacement.
glm::dvec3 skinVertex(const scene::Primitive& primitive, const scene::MeshInstance& instance, std::size_t v) {
    glm::dvec3 p(primitive.positions[v]);
    for (std::size_t t = 0; t < primitive.targets.size(); ++t)
        p += instance.morphWeights[t] * glm::dvec3(primitive.targets[t].positions[v]);
    if (instance.skinMatrices.empty()) return glm::dvec3(instance.world * glm::dvec4(p, 1.0));
    glm::dvec3 sum(0.0);
    for (const auto& set : primitive.influences)
        for (int i = 0; i < 4; ++i)
            sum += static_cast<double>(set.weights[v][i]) *
                   glm::dvec3(instance.skinMatrices[set.joints[v][i]] * glm::dvec4(p, 1.0));
    return sum;
}

// Random poses of a random skin with morph targets: every vertex lies in posedBounds' box.
TEST(SkinTest, PosedBoundsContainEveryVertexOfRandomPoses) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int trial = 0; trial < 50; ++trial) {
        scene::Primitive primitive;
        scene::Skin skin;
        const int joints = 1 + trial % 5;
        for (int j = 0; j < joints; ++j) {
            skin.joints.push_back(j);
            const glm::dquat r =
                glm::normalize(glm::dquat(unit(random), unit(random), unit(random), unit(random)));
            skin.inverseBindMatrices.push_back(
                glm::translate(glm::dmat4(1.0), 3.0 * glm::dvec3(unit(random), unit(random), unit(random))) *
                glm::mat4_cast(r));
        }
        scene::SkinInfluences set;
        scene::MorphTarget target;
        for (int v = 0; v < 40; ++v) {
            primitive.positions.emplace_back(unit(random), unit(random), unit(random));
            glm::vec4 w(std::abs(unit(random)), std::abs(unit(random)), 0.0f, std::abs(unit(random)));
            w /= w.x + w.y + w.z + w.w;
            set.weights.push_back(w);
            set.joints.emplace_back(random() % joints, random() % joints, random() % joints,
                                    random() % joints);
            target.positions.emplace_back(unit(random), unit(random), unit(random));
        }
        target.measure();
        primitive.influences.push_back(set);
        primitive.targets.push_back(target);
        primitive.boundsMin = primitive.boundsMax = primitive.positions[0];
        for (const auto& p : primitive.positions) {
            primitive.boundsMin = glm::min(primitive.boundsMin, p);
            primitive.boundsMax = glm::max(primitive.boundsMax, p);
        }
        const auto jointBoxes = scene::jointBindBoxes(primitive, skin);
        for (const bool skinned : {true, false}) {
            scene::MeshInstance instance;
            instance.world = glm::translate(glm::dmat4(1.0), glm::dvec3(5, -2, 1)) *
                             glm::mat4_cast(glm::normalize(glm::dquat(1.0, unit(random), unit(random), 0.3)));
            instance.morphWeights = {2.0 * unit(random)};
            if (skinned) {
                instance.skin = 0;
                for (int j = 0; j < joints; ++j) {
                    const glm::dquat r =
                        glm::normalize(glm::dquat(unit(random), unit(random), unit(random), unit(random)));
                    const glm::dmat4 jointWorld =
                        glm::translate(glm::dmat4(1.0),
                                       4.0 * glm::dvec3(unit(random), unit(random), unit(random))) *
                        glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), glm::dvec3(1.0 + 0.5 * unit(random)));
                    instance.skinMatrices.push_back(jointWorld *
                                                    skin.inverseBindMatrices[static_cast<std::size_t>(j)]);
                }
            }
            glm::dvec3 lo, hi;
            scene::posedBounds(primitive, instance, jointBoxes, lo, hi);
            for (std::size_t v = 0; v < primitive.positions.size(); ++v) {
                const glm::dvec3 p = skinVertex(primitive, instance, v);
                for (int axis = 0; axis < 3; ++axis) {
                    EXPECT_GE(p[axis], lo[axis] - 1e-9)
                        << "trial " << trial << " vertex " << v << " skinned " << skinned;
                    EXPECT_LE(p[axis], hi[axis] + 1e-9)
                        << "trial " << trial << " vertex " << v << " skinned " << skinned;
                }
            }
        }
    }
}

TEST(SkinTest, AnimationsOfSkinAndWeightsChannels) {
    GltfWriter writer = skinnedStrip(withMorph());
    const int times = writer.addFloats({0.0f, 1.0f}, "SCALAR");
    const int rotations = writer.addFloats({0, 0, 0, 1, 0, 0, 0.70710678f, 0.70710678f}, "VEC4");
    const int weights = writer.addFloats({0.0f, 1.0f}, "SCALAR");
    writer.push(
        "animations",
        {{"name", "bend"},
         {"samplers", {{{"input", times}, {"output", rotations}}, {{"input", times}, {"output", weights}}}},
         {"channels",
          {{{"sampler", 0}, {"target", {{"node", 2}, {"path", "rotation"}}}},
           {{"sampler", 1}, {"target", {{"node", 0}, {"path", "weights"}}}}}}});
    scene::Scene loaded = writer.load(testFolder() / "strip.gltf");
    ASSERT_EQ(loaded.animations.size(), 1u);
    EXPECT_EQ(loaded.animations[0].samplers[1].components, 1); // one weight per key: one target
    scene::applyAnimations(loaded, {}, 0.5);
    EXPECT_EQ(loaded.nodes[0].weights, (std::vector<double>{0.5}));
    EXPECT_NEAR(glm::degrees(glm::angle(loaded.nodes[2].rotation)), 45.0, 1e-5);
}

TEST(SkinTest, AWeightsChannelOnANodeWithoutTargetsIsIgnoredWithAWarning) {
    GltfWriter writer = skinnedStrip();
    const int times = writer.addFloats({0.0f, 1.0f}, "SCALAR");
    writer.push("animations",
                {{"samplers", {{{"input", times}, {"output", times}}}},
                 {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}}}});
    const scene::Scene loaded = writer.load(testFolder() / "strip.gltf");
    EXPECT_TRUE(loaded.animations[0].channels.empty());
    ASSERT_EQ(loaded.warnings.size(), 1u);
    EXPECT_NE(loaded.warnings[0].find("weights animated on a node without morph targets"), std::string::npos);
}

TEST(SkinTest, KeyframeTimesThatDecreaseAreRefused) {
    GltfWriter writer = skinnedStrip();
    const int times = writer.addFloats({0.0f, 2.0f, 1.0f}, "SCALAR");
    const int values = writer.addFloats({0, 0, 0, 1, 1, 1, 2, 2, 2}, "VEC3");
    writer.push("animations",
                {{"samplers", {{{"input", times}, {"output", values}}}},
                 {"channels", {{{"sampler", 0}, {"target", {{"node", 1}, {"path", "translation"}}}}}}});
    const std::string error = loadErrorOf(writer.write(testFolder() / "strip.gltf"));
    EXPECT_NE(error.find("keyframe times decrease at key 2 (animations[0].samplers[0].input)"),
              std::string::npos)
        << error;
}

} // namespace
} // namespace nacre::test
