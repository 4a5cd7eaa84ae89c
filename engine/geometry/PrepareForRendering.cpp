#include "geometry/PrepareForRendering.h"

#include "geometry/Displacement.h"
#include "geometry/Normals.h"
#include "geometry/Sanitize.h"
#include "geometry/Tangents.h"

namespace nacre::geometry {
namespace {

std::string place(std::size_t mesh, std::size_t primitive) {
    return "meshes[" + std::to_string(mesh) + "].primitives[" + std::to_string(primitive) + "]";
}

// NACRE_materials_displacement on every primitive whose material has it; nothing for the others.
void applyDisplacement(scene::Scene& scene, const PreparationOptions& options, PreparationReport& report) {
    bool any = false;
    for (const auto& material : scene.materials) any = any || material.displacement.has_value();
    if (!any) return;
    checkTriangleBudget(scene, options.maxTriangles); // counts only: refused before any allocation
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        for (std::size_t p = 0; p < scene.meshes[m].primitives.size(); ++p) {
            scene::Primitive& primitive = scene.meshes[m].primitives[p];
            if (primitive.material < 0 ||
                static_cast<std::size_t>(primitive.material) >= scene.materials.size())
                continue;
            const scene::Material& material = scene.materials[static_cast<std::size_t>(primitive.material)];
            if (!material.displacement || primitive.topology != scene::Topology::Triangles) continue;
            if (!primitive.influences.empty() || !primitive.targets.empty()) {
                // Subdivision makes new vertices that would need joints, weights and displacements
                // interpolated too; Nacre does not do that yet.
                report.warnings.push_back("displacement is not applied to a skinned or morphed primitive (" +
                                          place(m, p) + ")");
                continue;
            }
            DisplacementOptions displacementOptions;
            displacementOptions.maxTriangles = options.maxTriangles;
            displacementOptions.progress = options.progress;
            displacementOptions.where = place(m, p);
            const int normalSet =
                material.normalTexture.present() ? material.normalTexture.effectiveTexCoord() : -1;
            const DisplacementReport done =
                displacePrimitive(primitive, *material.displacement, scene, normalSet, displacementOptions);
            if (done.applied) ++report.displacedPrimitives;
            report.warnings.insert(report.warnings.end(), done.warnings.begin(), done.warnings.end());
        }
    }
    for (auto& material : scene.materials) material.displacement.reset(); // consumed: never applied twice
}

} // namespace

PreparationReport prepareForRendering(scene::Scene& scene, const PreparationOptions& options) {
    PreparationReport report;
    report.bakedTextures = bakeProceduralTextures(scene);
    applyDisplacement(scene, options, report);
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        for (std::size_t p = 0; p < scene.meshes[m].primitives.size(); ++p) {
            scene::Primitive& primitive = scene.meshes[m].primitives[p];
            if (primitive.topology != scene::Topology::Triangles) {
                // Points and lines have no faces: no flat normals (without NORMAL they draw unlit), no
                // tangents; their given vectors are still repaired.
                const SanitizeCounts fixed = sanitizeVertexData(primitive);
                report.vectorsRepaired += fixed.total();
                continue;
            }
            if (primitive.normals.empty()) {
                generateFlatNormals(primitive);
                ++report.flatNormalPrimitives;
            }
            const SanitizeCounts fixed = sanitizeVertexData(primitive);
            if (fixed.total() > 0) {
                report.vectorsRepaired += fixed.total();
                report.warnings.push_back(std::to_string(fixed.normalsReplaced) + " normal(s), " +
                                          std::to_string(fixed.tangentsReplaced) + " tangent(s) and " +
                                          std::to_string(fixed.handednessReplaced) +
                                          " tangent sign(s) were zero or NaN: replaced (" + place(m, p) +
                                          ")");
            }
            // -1 or a hand-made scene's bad index: the default material, which has no normal texture.
            const bool hasMaterial = primitive.material >= 0 &&
                                     static_cast<std::size_t>(primitive.material) < scene.materials.size();
            if (!hasMaterial || !primitive.tangents.empty()) continue;
            const scene::Material& material = scene.materials[static_cast<std::size_t>(primitive.material)];
            const scene::TextureRef& normalMap = material.normalTexture;
            // KHR_materials_anisotropy's direction is the tangent's, rotated: tangents from its texture's
            // set (or TEXCOORD_0) where the normal map does not ask for them.
            if (!normalMap.present() && !material.hasAnisotropy()) continue;
            const int set = normalMap.present() ? normalMap.effectiveTexCoord()
                            : material.anisotropyTexture.present()
                                ? material.anisotropyTexture.effectiveTexCoord()
                                : 0;
            if (static_cast<std::size_t>(set) >= primitive.texCoords.size()) {
                report.warnings.push_back(
                    std::string(normalMap.present() ? "the normal texture" : "the anisotropy") +
                    " reads TEXCOORD_" + std::to_string(set) + ", which the primitive lacks: no tangents, " +
                    (normalMap.present() ? "the normal map cannot apply (" : "no anisotropy direction (") +
                    place(m, p) + ")");
                continue;
            }
            generateTangents(primitive, set);
            ++report.tangentPrimitives;
        }
    }
    scene.warnings.insert(scene.warnings.end(), report.warnings.begin(), report.warnings.end());
    return report;
}

} // namespace nacre::geometry
