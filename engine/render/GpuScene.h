#pragma once
// The scene on the GPU: vertex and index buffers per primitive, textures (uploaded once per image
// and color space, with mipmaps), samplers, and the list of drawables (one per primitive instance).
// Built once at load; a frame only reads it.

#include "gl/Objects.h"
#include "render/ProgramVariants.h"
#include "render/SceneFeatures.h"
#include "scene/Scene.h"
#include "spatial/ObjectBvh.h"

#include <compare>
#include <cstdint>
#include <glm/glm.hpp>
#include <map>
#include <string>
#include <vector>

namespace nacre::render {

// Vertex attributes a primitive has (beyond position and normal, which every one has after
// geometry::prepareForRendering). They select the G-buffer program variant.
enum VertexFeature : std::uint32_t {
    VERTEX_TANGENTS = 1u << 0,
    VERTEX_UV0 = 1u << 1,
    VERTEX_UV1 = 1u << 2,
    VERTEX_COLOR0 = 1u << 3,
};

// A primitive's morph targets on the GPU (gbuffer.vert's HAS_MORPH): per (target, vertex) `texels`
// RGB32F displacements in a buffer texture: position, then normal and tangent where some target moves
// them (their texel, -1 where none does).
struct GpuMorphTargets {
    gl::Buffer buffer;
    gl::Texture deltas;
    int targets = 0;
    int vertexCount = 0;
    int texels = 1;
    int normalTexel = -1;
    int tangentTexel = -1;
};

struct GpuPrimitive {
    gl::VertexArray vertexArray;
    std::vector<gl::Buffer> buffers;
    gl::Buffer indexBuffer;
    GLsizei elementCount = 0; // indices, or vertices when not indexed
    bool indexed = false;
    std::uint32_t vertexFeatures = 0;
    int material = -1;
    int influenceSets = 0;          // JOINTS_n / WEIGHTS_n sets uploaded (0: cannot be skinned)
    GLenum drawMode = GL_TRIANGLES; // GL_LINES, GL_POINTS for glTF's lines and points (as lists)
    bool unlit = false;             // lines or points without normals: UnlitPass draws them, unlit
    GpuMorphTargets morph;          // targets 0: none
    // The G-buffer program's features this primitive draws with (variantBit("gbuffer", ...)): its vertex
    // attributes, the maps its material samples, its alpha and face modes, the scene's optional targets.
    // Baked at load: a draw only looks its program up.
    VariantBits variantBits = 0;
};

struct Drawable {
    int meshInstance = -1; // index into FlatScene::meshes
    int node = -1;         // the glTF node (FlatScene::meshes[meshInstance].node): --aov node
    int mesh = -1;
    int primitive = -1;
    glm::dmat4 world{1.0};
    glm::dvec3 worldBoundsMin{0.0}, worldBoundsMax{0.0}; // the posed box (scene::posedBounds), in double
    bool mirrored = false; // negative determinant: front faces wind clockwise (glTF 2.0 §3.7.4)
    // Its G-buffer program's features: the primitive's, and HAS_SKIN (HAS_SKIN_8), HAS_MORPH and
    // HAS_INSTANCES where this instance is skinned, morphed or one of EXT_mesh_gpu_instancing's.
    VariantBits variantBits = 0;
    // Motion, as the last pose set it (DrawUploadPass makes it camera-relative each frame): per joint
    // world(joint) * inverseBind (empty: not skinned), and the morph weights (empty: no targets).
    std::vector<glm::dmat4> skinMatrices;
    std::vector<double> morphWeights;
    std::vector<scene::JointBox> jointBoxes; // the skinned primitive's per-joint boxes, for its bounds
    // EXT_mesh_gpu_instancing: the node whose instance this is (-1: not instanced). Visible instances of
    // one node's primitive, adjacent in the draw order, draw as one instanced draw (DrawUploadPass).
    int instanceGroup = -1;
    bool moves() const { return !skinMatrices.empty() || !morphWeights.empty(); }
    bool needsDrawData() const { return moves() || instanceGroup >= 0; }
};

// What GpuScene::setPose did: the drawables' new boxes into the object BVH, refitted (or rebuilt when
// refitting had degraded it past ObjectBvh::REBUILD_COST_RATIO).
struct PoseUpdate {
    double boundsMs = 0.0; // the posed boxes of the moving drawables
    double refitMs = 0.0;  // the BVH's refit (and rebuild)
    bool rebuilt = false;
    std::size_t moved = 0; // drawables whose box was recomputed
};

struct MaterialTextures {
    GLuint baseColor = 0, metallicRoughness = 0, normal = 0, occlusion = 0, emissive = 0, specular = 0,
           specularColor = 0, clearcoat = 0, clearcoatRoughness = 0, clearcoatNormal = 0, sheenColor = 0,
           sheenRoughness = 0, anisotropy = 0, iridescence = 0, iridescenceThickness = 0;
    // The roughness in baseColor's alpha and the metallic in normal's, metallicRoughness 0
    // (MetallicRoughnessInAlpha.h: one texture sample fewer).
    bool metallicRoughnessInAlpha = false;
    // KHR_materials_sheen's roughness read from the sheen color map's alpha (same image and
    // coordinates), sheenRoughness 0.
    bool sheenRoughnessInColor = false;
};

struct TextureSettings {
    // Anisotropic filtering for trilinear samplers (1: off). Off by default: on llvmpipe 4x or more
    // costs about 30 ms of G-buffer time at 1280x720 on DamagedHelmet (19 -> 48 ms), which is more
    // than the whole frame's budget; a GPU pays almost nothing, so viewers on one may raise it.
    float maxAnisotropy = 1.0f;
};

class GpuScene {
  public:
    GpuScene(const scene::Scene& scene, const scene::FlatScene& flat,
             const TextureSettings& textureSettings = {});

    const scene::Scene& scene() const { return *scene_; }
    // In draw order: by program (Drawable::variantBits), then material, then instance group and
    // primitive (a node's instances adjacent), the flat scene's order within one.
    const std::vector<Drawable>& drawables() const { return drawables_; }
    // Over the drawables' world boxes (item i = drawables()[i]), built at construction: culling and rays.
    const spatial::ObjectBvh& objectBvh() const { return objectBvh_; }
    const GpuPrimitive& primitive(int mesh, int primitive) const;
    const scene::Material& material(int index) const; // -1: the glTF default material
    const MaterialTextures& textures(int material) const;
    GLuint sampler(int texture) const; // the GL sampler of a glTF texture
    // The material's std140 block (MaterialBlock.h), uploaded once; -1: the glTF default material.
    GLuint materialBlock(int material) const;
    const SceneFeatures& features() const { return features_; }
    // KHR_materials_sheen's directional albedo table (shading/SheenAlbedo.h, R32F, sheen_albedo.glsl's
    // uSheenAlbedo); 0 unless a material has sheen (features().sheenTarget).
    GLuint sheenAlbedoTable() const { return sheenAlbedo_.name(); }
    // A new pose of the same flat scene (the same instances: scene::applyAnimations changes only
    // transforms and weights): every drawable's transform, skin matrices, morph weights and box, and the
    // object BVH refitted.
    PoseUpdate setPose(const scene::FlatScene& flat);
    std::size_t textureBytes() const { return textureBytes_; }
    // The least perceptual roughness a drawn material can reach: roughnessFactor times the least green
    // value of its metallic-roughness texture (1 without one). Decides whether SH can carry the
    // specular environment light (GpuEnvironment).
    float minimumRoughness() const { return minimumRoughness_; }
    std::size_t bufferBytes() const { return bufferBytes_; }

  private:
    // The texture of `ref`'s image in that color space; with `alphaFrom`, its alpha replaced by channel
    // `alphaChannel` of the image of `alphaFrom` (MetallicRoughnessInAlpha.h). Uploaded once per key.
    GLuint textureFor(const scene::TextureRef& ref, bool srgb, const scene::TextureRef* alphaFrom = nullptr,
                      int alphaChannel = 0, bool unitNormals = false);
    // A normal map: its texels normalized before the mip chain is built (specular anti-aliasing).
    GLuint normalMapFor(const scene::TextureRef& ref, const scene::TextureRef* alphaFrom = nullptr,
                        int alphaChannel = 0) {
        return textureFor(ref, false, alphaFrom, alphaChannel, true);
    }

    const scene::Scene* scene_;
    std::vector<std::vector<GpuPrimitive>> primitives_; // [mesh][primitive]
    std::vector<Drawable> drawables_;
    spatial::ObjectBvh objectBvh_;
    struct TextureKey {
        int image = -1;
        bool srgb = false;
        int alphaImage = -1; // the image whose channel alphaChannel replaces the alpha; -1: none
        int alphaChannel = 0;
        bool unitNormals = false; // a normal map, its texels normalized first (UnitNormalTexels.h)
        auto operator<=>(const TextureKey&) const = default;
    };
    std::map<TextureKey, gl::Texture> textures_;
    std::vector<gl::Sampler> samplers_;              // per glTF sampler, then the default one
    std::vector<MaterialTextures> materialTextures_; // per material, then the default material
    std::vector<gl::Buffer> materialBlocks_;         // per material, then the default material
    scene::Material defaultMaterial_;
    SceneFeatures features_;
    gl::Texture sheenAlbedo_;
    std::size_t textureBytes_ = 0, bufferBytes_ = 0;
    float minimumRoughness_ = 1.0f;
};

} // namespace nacre::render
