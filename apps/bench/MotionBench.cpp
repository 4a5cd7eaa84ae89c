#include "MotionBench.h"

#include "common/SceneLoading.h"
#include "render/Renderer.h"
#include "scene/Animation.h"

#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <iostream>
#include <memory>

namespace nacre::bench {
namespace {

// A dense grid in the z = 0 plane facing +Z, GRID x GRID quads over [-1, 1]^2: enough vertices that
// the vertex work shows beside the fragment work at 1280x720 (a sample model's few thousand do not).
constexpr int GRID = 256;
constexpr int GRID_JOINTS = 16; // along x, each a child of the previous
constexpr int GRID_TARGETS = 4; // all four weighted

scene::Primitive gridPrimitive() {
    scene::Primitive p;
    for (int y = 0; y <= GRID; ++y)
        for (int x = 0; x <= GRID; ++x) {
            p.positions.emplace_back(-1.0f + 2.0f * x / GRID, -1.0f + 2.0f * y / GRID, 0.0f);
            p.normals.emplace_back(0.0f, 0.0f, 1.0f);
        }
    for (int y = 0; y < GRID; ++y)
        for (int x = 0; x < GRID; ++x) {
            const auto a = static_cast<std::uint32_t>(y * (GRID + 1) + x), b = a + 1,
                       c = a + static_cast<std::uint32_t>(GRID + 1), d = c + 1;
            p.indices.insert(p.indices.end(), {a, b, d, a, d, c});
        }
    p.boundsMin = glm::vec3(-1, -1, 0);
    p.boundsMax = glm::vec3(1, 1, 0);
    return p;
}

app::LoadedScene gridScene(bool skinned) {
    app::LoadedScene loaded;
    scene::Scene& s = loaded.scene;
    scene::Primitive primitive = gridPrimitive();
    scene::Mesh mesh;
    if (skinned) {
        // Eight influences a vertex: the two nearest joints along x in each set's first two slots.
        scene::SkinInfluences sets[2];
        for (const glm::vec3& p : primitive.positions) {
            const float u = (p.x + 1.0f) * 0.5f * (GRID_JOINTS - 1);
            const auto j = static_cast<std::uint16_t>(std::min<int>(static_cast<int>(u), GRID_JOINTS - 2));
            const float f = u - static_cast<float>(j);
            sets[0].joints.emplace_back(j, j + 1, j, j + 1);
            sets[0].weights.emplace_back(0.5f * (1 - f), 0.5f * f, 0.0f, 0.0f);
            sets[1].joints.emplace_back(j, j + 1, j, j + 1);
            sets[1].weights.emplace_back(0.5f * (1 - f), 0.5f * f, 0.0f, 0.0f);
        }
        primitive.influences = {sets[0], sets[1]};
        // Node 0 shows the mesh; nodes 1.. are the joints, each the previous one's child, at x_j in the
        // bind pose (the inverse bind matrices), each turned a little about +Y when posed: a curl.
        scene::Node meshNode;
        meshNode.mesh = 0;
        meshNode.skin = 0;
        s.nodes.push_back(meshNode);
        scene::Skin skin;
        for (int j = 0; j < GRID_JOINTS; ++j) {
            const double x = -1.0 + 2.0 * j / (GRID_JOINTS - 1);
            scene::Node joint;
            joint.translation = glm::dvec3(j == 0 ? x : 2.0 / (GRID_JOINTS - 1), 0.0, 0.0);
            joint.rotation = glm::angleAxis(0.05, glm::dvec3(0, 1, 0));
            joint.composeLocal();
            if (j + 1 < GRID_JOINTS) joint.children = {j + 2};
            s.nodes.push_back(joint);
            skin.joints.push_back(j + 1);
            skin.inverseBindMatrices.push_back(glm::translate(glm::dmat4(1.0), glm::dvec3(-x, 0.0, 0.0)));
        }
        s.skins.push_back(skin);
        s.scenes.push_back({"grid", {0, 1}});
    } else {
        for (int t = 0; t < GRID_TARGETS; ++t) {
            scene::MorphTarget target;
            for (const glm::vec3& p : primitive.positions)
                target.positions.emplace_back(0.0f, 0.0f, 0.1f * std::sin((t + 1) * 3.0f * p.x + p.y));
            target.measure();
            primitive.targets.push_back(target);
        }
        mesh.weights.assign(GRID_TARGETS, 0.25);
        scene::Node node;
        node.mesh = 0;
        s.nodes.push_back(node);
        s.scenes.push_back({"grid", {0}});
    }
    mesh.name = skinned ? "skinned grid" : "morphed grid";
    mesh.primitives.push_back(std::move(primitive));
    s.meshes.push_back(std::move(mesh));
    loaded.flat = scene::flatten(s, 0);
    return loaded;
}

// The pose baked into plain vertices: every skinned or morphed primitive's positions, normals and
// tangents as the GPU computes them, back in its node's object space, skin and targets removed.
app::LoadedScene baked(const app::LoadedScene& posed) {
    app::LoadedScene out = posed;
    for (const scene::MeshInstance& instance : posed.flat.meshes) {
        scene::Mesh& mesh = out.scene.meshes[static_cast<std::size_t>(instance.mesh)];
        const glm::dmat4 toObject = glm::inverse(instance.world);
        for (scene::Primitive& p : mesh.primitives) {
            const bool skinned = instance.skin >= 0 && !p.influences.empty();
            for (std::size_t v = 0; v < p.positions.size(); ++v) {
                glm::dvec3 position(p.positions[v]), normal(p.normals.empty() ? glm::vec3(0) : p.normals[v]);
                for (std::size_t t = 0; t < p.targets.size() && t < instance.morphWeights.size(); ++t) {
                    const double w = instance.morphWeights[t];
                    if (!p.targets[t].positions.empty())
                        position += w * glm::dvec3(p.targets[t].positions[v]);
                    if (!p.targets[t].normals.empty()) normal += w * glm::dvec3(p.targets[t].normals[v]);
                }
                if (skinned) {
                    glm::dmat4 m(0.0);
                    for (const auto& set : p.influences)
                        for (int i = 0; i < 4; ++i)
                            m += static_cast<double>(set.weights[v][i]) *
                                 instance.skinMatrices[set.joints[v][i]];
                    const glm::dmat4 object = toObject * m;
                    position = glm::dvec3(object * glm::dvec4(position, 1.0));
                    normal = glm::transpose(glm::inverse(glm::dmat3(object))) * normal;
                    if (!p.tangents.empty())
                        p.tangents[v] = glm::vec4(glm::vec3(glm::dmat3(object) * glm::dvec3(p.tangents[v])),
                                                  p.tangents[v].w);
                }
                p.positions[v] = glm::vec3(position);
                if (!p.normals.empty()) p.normals[v] = glm::vec3(glm::normalize(normal));
            }
            p.influences.clear();
            p.targets.clear();
            p.boundsMin = p.boundsMax = p.positions.front();
            for (const glm::vec3& q : p.positions) {
                p.boundsMin = glm::min(p.boundsMin, q);
                p.boundsMax = glm::max(p.boundsMax, q);
            }
        }
        mesh.weights.clear();
    }
    for (scene::Node& node : out.scene.nodes) {
        node.skin = -1;
        node.weights.clear();
    }
    out.flat = scene::flatten(out.scene, posed.flat.sceneIndex);
    return out;
}

struct Pair {
    std::string name;
    app::LoadedScene moving, still;
};

double gbufferMs(const render::FrameStats& stats) {
    for (const auto& pass : stats.passes)
        if (pass.name == "gbuffer") return pass.gpuMs;
    return 0.0;
}

} // namespace

std::vector<MotionRow> runMotionBench(const MotionBenchOptions& options, std::ostream& out,
                                      std::ostream& errors) {
    std::vector<Pair> pairs;
    const auto sample = [&](const char* model, double time) {
        const auto file = options.sharedAssets / "gltf" / model / "glTF" / (std::string(model) + ".gltf");
        if (!std::filesystem::exists(file)) {
            errors << "nacre-bench: " << file.string() << " is absent: " << model << " skipped\n";
            return;
        }
        app::LoadedScene loaded = app::loadScene(file, std::nullopt);
        scene::applyAnimations(loaded.scene, {}, time);
        loaded.flat = scene::flatten(loaded.scene, loaded.flat.sceneIndex);
        char name[64];
        std::snprintf(name, sizeof(name), "%s t=%.1f", model, time);
        Pair pair{name, loaded, baked(loaded)};
        pairs.push_back(std::move(pair));
    };
    sample("CesiumMan", 1.0);
    sample("Fox", 0.5);
    {
        app::LoadedScene skinned = gridScene(true);
        pairs.push_back({"skinned grid (8 infl.)", skinned, baked(skinned)});
        app::LoadedScene morphed = gridScene(false);
        pairs.push_back({"morphed grid (4 targets)", morphed, baked(morphed)});
    }

    render::FrameSettings settings;
    settings.width = options.width;
    settings.height = options.height;
    out << "\nmotion: the G-buffer pass of a posed skinned or morphed scene against the same pose baked into "
           "plain vertices (same pixels), alternating frame by frame; moving/baked: median of the pairs' "
           "ratios (target <= 1.20)\n";
    std::printf("%-26s %9s %-22s %-22s %12s\n", "scene", "vertices", "moving gbuffer", "baked gbuffer",
                "moving/baked");
    std::fflush(stdout);
    std::vector<MotionRow> rows;
    for (Pair& pair : pairs) {
        // Both from the moving scene's camera: the baked one frames the same pose alike anyway.
        const float aspect = static_cast<float>(settings.width) / static_cast<float>(settings.height);
        const render::CameraView view =
            render::cameraFramingBounds(pair.moving.flat.boundsMin, pair.moving.flat.boundsMax, aspect);
        render::LightSet lights;
        lights.lights.push_back(render::defaultDirectionalLight(view));
        render::GpuScene moving(pair.moving.scene, pair.moving.flat),
            still(pair.still.scene, pair.still.flat);
        render::Renderer movingRenderer(gl::defaultShaderRoot()), stillRenderer(gl::defaultShaderRoot());
        movingRenderer.render(moving, view, lights, settings); // warm-up: compiles, first-use costs
        stillRenderer.render(still, view, lights, settings);
        std::vector<double> a, b, ratios;
        for (int round = 0; round < options.frames; ++round) {
            const double m = gbufferMs(movingRenderer.render(moving, view, lights, settings));
            const double s = gbufferMs(stillRenderer.render(still, view, lights, settings));
            a.push_back(m);
            b.push_back(s);
            ratios.push_back(m / s);
        }
        MotionRow row;
        row.name = pair.name;
        for (const auto& mesh : pair.moving.scene.meshes)
            for (const auto& p : mesh.primitives) row.vertices += p.positions.size();
        row.moving = summarize(a);
        row.baked = summarize(b);
        row.ratio = summarize(ratios).median;
        std::printf("%-26s %9zu %-22s %-22s %12.3f\n", row.name.c_str(), row.vertices,
                    cell(row.moving).c_str(), cell(row.baked).c_str(), row.ratio);
        std::fflush(stdout);
        rows.push_back(row);
    }
    return rows;
}

} // namespace nacre::bench
