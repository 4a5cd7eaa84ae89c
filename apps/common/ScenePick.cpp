#include "common/ScenePick.h"

#include "spatial/PixelRay.h"

#include <cstdio>
#include <map>
#include <utility>

namespace nacre::app {

ScenePicker::ScenePicker(const LoadedScene& loaded, const render::GpuScene& gpuScene)
    : loaded_(&loaded), gpuScene_(&gpuScene) {
    std::map<std::pair<int, int>, std::uint32_t> shapeOf; // (mesh, primitive) -> its triangle BVH
    for (const auto& drawable : gpuScene.drawables()) {
        const scene::Primitive& primitive = loaded.scene.meshes.at(static_cast<std::size_t>(drawable.mesh))
                                                .primitives.at(static_cast<std::size_t>(drawable.primitive));
        auto found = shapeOf.find({drawable.mesh, drawable.primitive});
        if (found == shapeOf.end()) {
            found = shapeOf
                        .emplace(std::make_pair(drawable.mesh, drawable.primitive),
                                 static_cast<std::uint32_t>(shapes_.size()))
                        .first;
            // Rays hit triangles only: points and lines get an empty tree.
            if (primitive.topology == scene::Topology::Triangles)
                shapes_.emplace_back(primitive.positions, primitive.indices);
            else
                shapes_.emplace_back(std::span<const glm::vec3>(), std::span<const std::uint32_t>());
        }
        const bool doubleSided = gpuScene.material(primitive.material).doubleSided;
        instances_.push_back({drawable.world, found->second,
                              doubleSided ? spatial::FaceCulling::None : spatial::FaceCulling::BackFaces});
    }
    rays_ = std::make_unique<spatial::RayScene>(gpuScene.objectBvh(), instances_, shapes_);
}

PickResult ScenePicker::pick(const render::CameraView& view, int width, int height, double x,
                             double y) const {
    PickResult out;
    out.ray = spatial::pixelRay(view.eye, view.worldFromCamera, view.projection, view.orthographic, width,
                                height, x, y);
    out.hit = rays_->intersect(out.ray);
    if (!out.hit) return out;
    const auto& loaded = *loaded_;
    const spatial::RayHit& hit = out.hit;
    const render::Drawable& drawable = gpuScene_->drawables()[hit.object];
    const scene::MeshInstance& instance =
        loaded.flat.meshes.at(static_cast<std::size_t>(drawable.meshInstance));
    const scene::Mesh& mesh = loaded.scene.meshes.at(static_cast<std::size_t>(drawable.mesh));
    const scene::Primitive& primitive = mesh.primitives.at(static_cast<std::size_t>(drawable.primitive));
    const scene::Material& material = gpuScene_->material(primitive.material);
    std::size_t corner[3];
    for (std::size_t k = 0; k < 3; ++k)
        corner[k] =
            primitive.indices.empty() ? 3 * hit.triangle + k : primitive.indices[3 * hit.triangle + k];
    const glm::dvec3 weights(hit.barycentric);
    glm::dvec3 local(0.0), localNormal(0.0);
    for (int k = 0; k < 3; ++k) {
        local += weights[k] * glm::dvec3(primitive.positions[corner[k]]);
        if (!primitive.normals.empty()) localNormal += weights[k] * glm::dvec3(primitive.normals[corner[k]]);
    }
    const glm::dvec3 p0(primitive.positions[corner[0]]), p1(primitive.positions[corner[1]]),
        p2(primitive.positions[corner[2]]);
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(drawable.world)));
    // Facing the viewer on a double-sided material's back face, as the G-buffer's normal.
    const double side = hit.frontFace ? 1.0 : -1.0;
    out.geometricNormal = side * glm::normalize(normalMatrix * glm::cross(p1 - p0, p2 - p0));
    out.normal = glm::length(localNormal) > 0.0 ? side * glm::normalize(normalMatrix * localNormal)
                                                : out.geometricNormal;
    out.position = glm::dvec3(drawable.world * glm::dvec4(local, 1.0));
    out.node = instance.node;
    out.nodeName = loaded.scene.nodes.at(static_cast<std::size_t>(instance.node)).name;
    out.mesh = drawable.mesh;
    out.meshName = mesh.name;
    out.primitive = drawable.primitive;
    out.material = primitive.material;
    out.materialName = primitive.material < 0 ? "(default)" : material.name;
    out.materialData = &material;
    return out;
}

std::vector<std::string> describeMaterial(const scene::Material& material) {
    char line[160];
    std::vector<std::string> out;
    const glm::vec4& c = material.baseColorFactor;
    std::snprintf(line, sizeof line, "base color %.4g %.4g %.4g %.4g", c.x, c.y, c.z, c.w);
    out.emplace_back(line);
    std::snprintf(line, sizeof line, "metallic %.4g", material.metallicFactor);
    out.emplace_back(line);
    std::snprintf(line, sizeof line, "roughness %.4g", material.roughnessFactor);
    out.emplace_back(line);
    const glm::vec3 e = material.emission();
    if (e != glm::vec3(0.0f)) {
        std::snprintf(line, sizeof line, "emission %.4g %.4g %.4g", e.x, e.y, e.z);
        out.emplace_back(line);
    }
    std::string textures;
    const auto add = [&](const scene::TextureRef& ref, const char* name) {
        if (ref.texture < 0) return;
        textures += textures.empty() ? name : std::string(", ") + name;
    };
    add(material.baseColorTexture, "base color");
    add(material.metallicRoughnessTexture, "metallic-roughness");
    add(material.normalTexture, "normal");
    add(material.occlusionTexture, "occlusion");
    add(material.emissiveTexture, "emissive");
    add(material.specularTexture, "specular");
    add(material.specularColorTexture, "specular color");
    out.push_back("textures " + (textures.empty() ? std::string("none") : textures));
    return out;
}

} // namespace nacre::app
