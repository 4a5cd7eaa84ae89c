#pragma once
// What a scene's materials use, which decides the G-buffer's optional targets and the lighting
// variant (GpuScene::features, read by the frame plan). A scene without a feature pays nothing for it.

namespace nacre::render {

struct SceneFeatures {
    bool specularTarget = false;    // any material with KHR_materials_ior/specular away from defaults
    bool emission = false;          // any material that emits
    bool coatTarget = false;        // any material with KHR_materials_clearcoat (a factor above 0)
    bool sheenTarget = false;       // any material with KHR_materials_sheen (a color above 0)
    bool anisotropyTarget = false;  // any material with KHR_materials_anisotropy (a strength above 0)
    bool iridescenceTarget = false; // any material with KHR_materials_iridescence (a factor above 0)
    bool drawData = false;          // any drawable skinned, morphed or instanced: DrawUpload runs first
    bool unlitPrimitives = false;   // lines or points without normals: the Unlit pass draws them
};

} // namespace nacre::render
