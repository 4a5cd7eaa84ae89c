#pragma once
// The surface under a pixel, by a ray through the object BVH and one triangle BVH per mesh primitive:
// what nacre-shot --pick prints and what the viewer's panel shows under the cursor. Built once per
// GpuScene (the triangle BVHs), then asked per pixel. Single-sided materials are hit from their front
// only, as the frame draws them.

#include "common/SceneLoading.h"
#include "render/CameraView.h"
#include "render/GpuScene.h"
#include "spatial/ObjectBvh.h"
#include "spatial/RayScene.h"
#include "spatial/TriangleBvh.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

namespace nacre::app {

struct PickResult {
    spatial::Ray ray;
    spatial::RayHit hit; // hit.object indexes GpuScene::drawables()
    // Set only when hit:
    int node = -1;
    std::string nodeName;
    int mesh = -1, primitive = -1;
    std::string meshName;
    int material = -1;                             // -1: the glTF default material
    std::string materialName;                      // "(default)" for -1
    const scene::Material* materialData = nullptr; // GpuScene::material(material)
    glm::dvec3 position{0.0};                      // world
    glm::dvec3 normal{0.0}; // shading normal, facing the viewer on a double-sided back face
    glm::dvec3 geometricNormal{0.0};
    explicit operator bool() const { return static_cast<bool>(hit); }
};

class ScenePicker {
  public:
    // Both must outlive the picker.
    ScenePicker(const LoadedScene& loaded, const render::GpuScene& gpuScene);

    // Pixel (x, y) of a width x height frame (y down from the top row; the pixel's center for
    // integers, as spatial::pixelRay).
    PickResult pick(const render::CameraView& view, int width, int height, double x, double y) const;

  private:
    const LoadedScene* loaded_;
    const render::GpuScene* gpuScene_;
    std::vector<spatial::TriangleBvh> shapes_;
    std::vector<spatial::RayInstance> instances_;
    std::unique_ptr<spatial::RayScene> rays_;
};

// The material's values in one line each ("base color 0.8 0.8 0.8 1", "metallic 0", ...,
// "textures base color, normal" or "textures none"), for the panel and --print-pick.
std::vector<std::string> describeMaterial(const scene::Material& material);

} // namespace nacre::app
