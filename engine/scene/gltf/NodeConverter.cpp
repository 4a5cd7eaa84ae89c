#include "NodeConverter.h"

#include "ExtensionValues.h"

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <numbers>

namespace nacre::scene::gltf {
namespace {

float positive(double value, const LoadContext& context, const std::string& where) {
    if (!(value > 0.0) || !std::isfinite(value)) context.fail("value must be a finite number > 0", where);
    return static_cast<float>(value);
}

Camera convertCamera(const tinygltf::Camera& source, std::size_t index, const LoadContext& context) {
    const std::string where = at("cameras", index);
    Camera camera;
    camera.name = source.name;
    if (source.type == "perspective") {
        const auto& p = source.perspective;
        camera.type = Camera::Type::Perspective;
        camera.yfov = positive(p.yfov, context, where + ".perspective.yfov");
        camera.znear = positive(p.znear, context, where + ".perspective.znear");
        // tinygltf stores an absent aspectRatio / zfar as 0 (both must be > 0 when present).
        if (p.aspectRatio != 0.0)
            camera.aspectRatio = positive(p.aspectRatio, context, where + ".perspective.aspectRatio");
        if (p.zfar != 0.0) {
            if (!(p.zfar > p.znear))
                context.fail("zfar must be greater than znear", where + ".perspective.zfar");
            camera.zfar = static_cast<float>(p.zfar);
        }
    } else if (source.type == "orthographic") {
        const auto& o = source.orthographic;
        camera.type = Camera::Type::Orthographic;
        if (o.xmag == 0.0 || !std::isfinite(o.xmag))
            context.fail("xmag must be finite and not zero", where + ".orthographic.xmag");
        if (o.ymag == 0.0 || !std::isfinite(o.ymag))
            context.fail("ymag must be finite and not zero", where + ".orthographic.ymag");
        if (!(o.znear >= 0.0)) context.fail("znear must be >= 0", where + ".orthographic.znear");
        if (!(o.zfar > o.znear))
            context.fail("zfar must be greater than znear", where + ".orthographic.zfar");
        camera.xmag = static_cast<float>(o.xmag);
        camera.ymag = static_cast<float>(o.ymag);
        camera.znear = static_cast<float>(o.znear);
        camera.zfar = static_cast<float>(o.zfar);
    } else {
        context.fail("unknown camera type \"" + source.type + "\"", where + ".type");
    }
    return camera;
}

// extras {"nacre": {"attenuation": [kc, kl, kq]}}: the course's classic 1 / (kc + kl d + kq d^2).
std::optional<glm::vec3> classicAttenuation(const tinygltf::Value& extras, const LoadContext& context,
                                            const std::string& where) {
    if (!extras.IsObject() || !extras.Has("nacre")) return std::nullopt;
    const tinygltf::Value& nacre = extras.Get("nacre");
    const std::string place = where + ".extras.nacre";
    if (!nacre.IsObject()) context.fail("extras.nacre is not an object", place);
    const auto coefficients = optionalVector<3>(nacre, "attenuation", context, place);
    if (!coefficients) return std::nullopt;
    const glm::dvec3 k = *coefficients;
    if (!(k.x >= 0.0 && k.y >= 0.0 && k.z >= 0.0) || k.x + k.y + k.z <= 0.0)
        context.fail("attenuation coefficients must be >= 0 and not all 0", place + ".attenuation");
    return glm::vec3(k);
}

Light convertLight(const tinygltf::Light& source, std::size_t index, const LoadContext& context) {
    const std::string where = "extensions.KHR_lights_punctual." + at("lights", index);
    Light light;
    light.name = source.name;
    if (source.type == "directional") {
        light.type = Light::Type::Directional;
    } else if (source.type == "point") {
        light.type = Light::Type::Point;
    } else if (source.type == "spot") {
        light.type = Light::Type::Spot;
        const double inner = source.spot.innerConeAngle;
        const double outer = source.spot.outerConeAngle;
        if (!validSpotCones(inner, outer))
            context.fail("spot cone angles must satisfy 0 <= innerConeAngle < outerConeAngle <= pi/2",
                         where + ".spot");
        light.innerConeAngle = static_cast<float>(inner);
        light.outerConeAngle = static_cast<float>(outer);
    } else {
        context.fail("unknown light type \"" + source.type + "\"", where + ".type");
    }
    light.color = glm::vec3(vectorOr<3>(source.color, glm::dvec3(1.0), context, where + ".color"));
    if (!(source.intensity >= 0.0)) context.fail("intensity must be >= 0", where + ".intensity");
    // Beyond the float range the intensity saturates (a double cast to float there is undefined).
    constexpr double FLOAT_MAX = std::numeric_limits<float>::max();
    if (source.intensity > FLOAT_MAX)
        context.warn("intensity " + std::to_string(source.intensity) + " does not fit a float: clamped",
                     where + ".intensity");
    light.intensity = static_cast<float>(std::min(source.intensity, FLOAT_MAX));
    // tinygltf stores an absent range as 0; the extension requires range > 0 when present.
    if (source.range != 0.0) light.range = positive(source.range, context, where + ".range");
    light.classicAttenuation = classicAttenuation(source.extras, context, where);
    return light;
}

// The node's TRS (kept for animations) or matrix, and its local matrix composed in double.
void setLocalTransform(Node& out, const tinygltf::Node& node, const LoadContext& context,
                       const std::string& where) {
    if (!node.matrix.empty()) {
        if (node.matrix.size() != 16) context.fail("matrix must have 16 numbers", where + ".matrix");
        if (!node.translation.empty() || !node.rotation.empty() || !node.scale.empty())
            context.fail("a node has either matrix or TRS, not both (§3.5.2)", where);
        for (int column = 0; column < 4; ++column) // glTF matrices are column-major, as glm's
            for (int row = 0; row < 4; ++row)
                out.local[column][row] = node.matrix[static_cast<std::size_t>(column * 4 + row)];
        out.hasMatrix = true;
        return;
    }
    out.translation = vectorOr<3>(node.translation, glm::dvec3(0.0), context, where + ".translation");
    out.scale = vectorOr<3>(node.scale, glm::dvec3(1.0), context, where + ".scale");
    if (!node.rotation.empty()) {
        if (node.rotation.size() != 4) context.fail("rotation must have 4 numbers", where + ".rotation");
        // glTF stores (x, y, z, w); glm's constructor takes w first.
        const glm::dquat rotation(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        const double length = glm::length(rotation);
        if (!(length > 1e-12) || !std::isfinite(length))
            context.fail("rotation is not a unit quaternion", where + ".rotation");
        out.rotation = rotation / length; // exporters round; a slightly long quaternion would also scale
    }
    out.composeLocal();
}

void checkIndex(int index, std::size_t count, const char* what, const LoadContext& context,
                const std::string& where) {
    if (index >= 0 && static_cast<std::size_t>(index) >= count)
        context.fail(std::string(what) + " index " + std::to_string(index) + " out of range (" +
                         std::to_string(count) + ")",
                     where);
}

void checkForest(const std::vector<Node>& nodes, int maxDepth, const LoadContext& context) {
    std::vector<int> parent(nodes.size(), -1);
    for (std::size_t n = 0; n < nodes.size(); ++n)
        for (const int child : nodes[n].children) {
            const auto c = static_cast<std::size_t>(child);
            if (child == static_cast<int>(n))
                context.fail("node cycle: the node is its own child", at("nodes", n));
            if (parent[c] >= 0)
                context.fail("node " + std::to_string(child) + " has two parents (" +
                                 std::to_string(parent[c]) + " and " + std::to_string(n) + ")",
                             at("nodes", n) + ".children");
            parent[c] = static_cast<int>(n);
        }
    // With at most one parent each, a cycle is a loop of parent links. Each node's depth (1 at a root)
    // is found by walking up to a node whose depth is known, so that a long chain costs one walk, not
    // one a node; a walk longer than the node count is a cycle.
    std::vector<int> depth(nodes.size(), 0);
    std::vector<std::size_t> chain;
    for (std::size_t start = 0; start < nodes.size(); ++start) {
        chain.clear();
        int n = static_cast<int>(start);
        while (n >= 0 && depth[static_cast<std::size_t>(n)] == 0) {
            chain.push_back(static_cast<std::size_t>(n));
            if (chain.size() > nodes.size())
                context.fail("node cycle through nodes[" + std::to_string(start) + "]",
                             at("nodes", start) + ".children");
            n = parent[static_cast<std::size_t>(n)];
        }
        int known = n >= 0 ? depth[static_cast<std::size_t>(n)] : 0;
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
            depth[*it] = ++known;
            if (known > maxDepth)
                context.fail("the node hierarchy is deeper than the limit of " + std::to_string(maxDepth) +
                                 " levels (nacre-shot --max-node-depth N raises it)",
                             at("nodes", *it));
        }
    }
}

} // namespace

std::vector<Camera> convertCameras(const tinygltf::Model& model, const LoadContext& context) {
    std::vector<Camera> cameras;
    for (std::size_t i = 0; i < model.cameras.size(); ++i)
        cameras.push_back(convertCamera(model.cameras[i], i, context));
    return cameras;
}

std::vector<Light> convertLights(const tinygltf::Model& model, const LoadContext& context) {
    std::vector<Light> lights;
    for (std::size_t i = 0; i < model.lights.size(); ++i)
        lights.push_back(convertLight(model.lights[i], i, context));
    return lights;
}

std::vector<Node> convertNodes(const tinygltf::Model& model, int maxDepth, LoadContext& context) {
    std::vector<Node> nodes;
    for (std::size_t i = 0; i < model.nodes.size(); ++i) {
        const tinygltf::Node& source = model.nodes[i];
        const std::string where = at("nodes", i);
        Node node;
        node.name = source.name;
        setLocalTransform(node, source, context, where);
        for (std::size_t c = 0; c < source.children.size(); ++c) {
            const int child = source.children[c];
            if (child < 0 || static_cast<std::size_t>(child) >= model.nodes.size())
                context.fail("node index " + std::to_string(child) + " out of range (" +
                                 std::to_string(model.nodes.size()) + " nodes)",
                             where + "." + at("children", c));
        }
        node.children = source.children;
        checkIndex(source.mesh, model.meshes.size(), "mesh", context, where + ".mesh");
        checkIndex(source.camera, model.cameras.size(), "camera", context, where + ".camera");
        node.mesh = source.mesh;
        node.camera = source.camera;
        if (const auto* light = findExtension(source.extensions, "KHR_lights_punctual", context, where)) {
            const std::string place = where + ".extensions.KHR_lights_punctual.light";
            const auto index =
                optionalInteger(*light, "light", context, where + ".extensions.KHR_lights_punctual");
            if (!index || *index < 0) context.fail("light index missing or negative", place);
            checkIndex(*index, model.lights.size(), "light", context, place);
            node.light = *index;
        }
        checkIndex(source.skin, model.skins.size(), "skin", context, where + ".skin");
        if (source.skin >= 0 && source.mesh < 0)
            context.warn("a skin on a node without a mesh does nothing", where + ".skin");
        node.skin = source.mesh >= 0 ? source.skin : -1;
        for (std::size_t w = 0; w < source.weights.size(); ++w)
            if (!std::isfinite(source.weights[w]))
                context.fail("morph weight is not finite", where + "." + at("weights", w));
        node.weights = source.weights;
        nodes.push_back(std::move(node));
    }
    checkForest(nodes, maxDepth, context);
    return nodes;
}

void convertScenes(const tinygltf::Model& model, Scene& scene, LoadContext& context) {
    for (std::size_t s = 0; s < model.scenes.size(); ++s) {
        SceneRoots roots;
        roots.name = model.scenes[s].name;
        for (std::size_t r = 0; r < model.scenes[s].nodes.size(); ++r) {
            const int node = model.scenes[s].nodes[r];
            if (node < 0 || static_cast<std::size_t>(node) >= model.nodes.size())
                context.fail("node index " + std::to_string(node) + " out of range (" +
                                 std::to_string(model.nodes.size()) + " nodes)",
                             at("scenes", s) + "." + at("nodes", r));
            roots.nodes.push_back(node);
        }
        scene.scenes.push_back(std::move(roots));
    }
    if (model.defaultScene >= 0) {
        if (static_cast<std::size_t>(model.defaultScene) >= scene.scenes.size())
            context.fail("scene index " + std::to_string(model.defaultScene) + " out of range (" +
                             std::to_string(scene.scenes.size()) + " scenes)",
                         "scene");
        scene.defaultScene = model.defaultScene;
    }
    if (scene.scenes.empty() && !scene.nodes.empty()) {
        // §3.4 lets a file have no scene (a library of assets); show its root nodes rather than nothing.
        SceneRoots roots;
        roots.name = "(all root nodes)";
        std::vector<bool> isChild(scene.nodes.size(), false);
        for (const Node& node : scene.nodes)
            for (const int child : node.children) isChild[static_cast<std::size_t>(child)] = true;
        for (std::size_t n = 0; n < scene.nodes.size(); ++n)
            if (!isChild[n]) roots.nodes.push_back(static_cast<int>(n));
        scene.scenes.push_back(std::move(roots));
        context.warn("the file defines no scene: one was made of every root node", "scenes");
    }
}

} // namespace nacre::scene::gltf
