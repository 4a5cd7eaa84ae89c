#pragma once
// The scene model: what a glTF file describes, in plain CPU data, validated and independent of GL.
// Everything the renderer reads about a scene is here; the loader (Gltf.h) fills it.

#include "scene/Animation.h"

#include <algorithm>
#include <cstdint>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace nacre::scene {

// ---- Images, samplers, textures (glTF 2.0 §3.8) ------------------------------------------------

// Decoded pixels, always 8-bit RGBA (the PNG/JPEG sources glTF allows are 8 or 16 bits; 16-bit sources
// are rounded to 8 bits, which is what the texture formats Nacre uploads hold anyway).
struct Image {
    std::string name; // uri or name, for messages
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba; // width * height * 4, rows top to bottom as stored in the file
};

// GL enum values, as glTF stores them (glTF 2.0 §5.26).
struct Sampler {
    int magFilter = 0x2601; // GL_LINEAR      (glTF: undefined -> implementation choice)
    int minFilter = 0x2703; // GL_LINEAR_MIPMAP_LINEAR
    int wrapS = 0x2901;     // GL_REPEAT
    int wrapT = 0x2901;
};

struct Texture {
    int image = -1;   // index into Scene::images
    int sampler = -1; // index into Scene::samplers, -1: default sampler
};

// KHR_texture_transform: uv' = T * R * S * uv, applied before sampling.
struct TextureTransform {
    glm::vec2 offset{0.0f};
    float rotation = 0.0f; // radians, counter-clockwise in UV space (see the extension's spec)
    glm::vec2 scale{1.0f};
    std::optional<int> texCoord; // overrides TextureRef::texCoord when present

    glm::mat3 matrix() const; // the 3x3 UV matrix T * R * S
};

struct TextureRef {
    int texture = -1; // index into Scene::textures; -1: no texture
    int texCoord = 0; // which TEXCOORD_n set
    std::optional<TextureTransform> transform;
    bool present() const { return texture >= 0; }
    int effectiveTexCoord() const {
        return transform && transform->texCoord ? *transform->texCoord : texCoord;
    }
    // Whether both references read their texture at the same coordinates: the same TEXCOORD set and
    // the same KHR_texture_transform matrix (or none).
    bool mapsLike(const TextureRef& other) const;
};

// ---- Materials (glTF 2.0 §3.9 and the KHR extensions Nacre supports) -----------------------------

enum class AlphaMode { Opaque, Mask, Blend };

// The course's procedural texture: Perlin noise (Ken Perlin's improved noise, 2002), summed over
// octaves (frequency doubling, amplitude halving), evaluated over texture coordinates. Evaluated by
// geometry/Perlin.h; see docs/displacement.md.
struct PerlinNoiseParams {
    float frequency = 4.0f; // lattice cells per UV unit at the first octave (whole numbers tile)
    int octaves = 4;        // 1..16
    std::uint32_t seed = 0; // permutation seed
};

// NACRE_materials_displacement (docs/displacement.md): the mesh is subdivided `subdivisions` times,
// then every vertex moves along its smooth normal by h = factor * t + offset, t in [0, 1] the
// texture's red channel (linear) or the Perlin noise, in object units.
struct Displacement {
    enum class Scheme { Loop, Linear };
    enum class Normals { Uniform, Angle, Area }; // the course's weightings for the recomputed normals
    TextureRef texture;                          // red channel, linear; absent when `procedural`
    std::optional<PerlinNoiseParams> procedural; // in place of the texture
    float factor = 1.0f;
    float offset = 0.0f;
    int subdivisions = 0;
    Scheme scheme = Scheme::Loop;
    Normals normals = Normals::Angle;
};

// NACRE_texture_procedural: one material input taken from Perlin noise, t in [0, 1] mixing two values.
// Baked at load into an ordinary texture (geometry::bakeProceduralTextures) of `resolution` squared.
struct ProceduralTexture {
    PerlinNoiseParams noise;
    int texCoord = 0;
    int resolution = 256;
    glm::vec4 low{0.0f};  // the value at t = 0 (base color: linear RGBA; roughness: x)
    glm::vec4 high{1.0f}; // the value at t = 1
};

// KHR_materials_pbrSpecularGlossiness (archived by Khronos), as the file gives it. Nacre converts it
// to the metallic-roughness model at load (scene/SpecularGlossiness.h); the record stays for messages
// and tests.
struct SpecularGlossiness {
    glm::vec4 diffuseFactor{1.0f};
    TextureRef diffuseTexture; // sRGB RGB, linear alpha
    glm::vec3 specularFactor{1.0f};
    float glossinessFactor = 1.0f;
    TextureRef specularGlossinessTexture; // sRGB RGB specular, linear A glossiness
};

struct Material {
    std::string name;

    // pbrMetallicRoughness
    glm::vec4 baseColorFactor{1.0f};
    TextureRef baseColorTexture; // sRGB, RGBA
    float metallicFactor = 1.0f;
    float roughnessFactor = 1.0f;
    TextureRef metallicRoughnessTexture; // linear; G = roughness, B = metallic

    TextureRef normalTexture; // linear, tangent space
    float normalScale = 1.0f;
    TextureRef occlusionTexture; // linear, R channel
    float occlusionStrength = 1.0f;
    TextureRef emissiveTexture; // sRGB
    glm::vec3 emissiveFactor{0.0f};
    float emissiveStrength = 1.0f; // KHR_materials_emissive_strength

    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;

    // KHR_materials_unlit: the surface's color (base color x texture x vertex color) is its radiance,
    // whatever the lights and the environment; only the base color, alpha and double-sidedness apply.
    bool unlit = false;

    // KHR_materials_clearcoat: a colorless dielectric coat (ior 1.5) over the material. Absent (factor
    // 0) for every material without the extension; the coat's normal is the geometric one unless its
    // own normal texture is given (the base's normal map does not apply to it).
    float clearcoatFactor = 0.0f;
    TextureRef clearcoatTexture; // linear, R channel
    float clearcoatRoughnessFactor = 0.0f;
    TextureRef clearcoatRoughnessTexture; // linear, G channel
    TextureRef clearcoatNormalTexture;    // linear, tangent space
    float clearcoatNormalScale = 1.0f;
    bool hasClearcoat() const { return clearcoatFactor > 0.0f; }

    // KHR_materials_sheen: fibres over the material (cloth), a grazing lobe of their own color and
    // roughness on the base's normal. Absent (color 0) for every material without the extension: the
    // texture multiplies the factor, so a black factor is no sheen whatever its texture.
    glm::vec3 sheenColorFactor{0.0f};
    TextureRef sheenColorTexture; // sRGB, RGB channels
    float sheenRoughnessFactor = 0.0f;
    TextureRef sheenRoughnessTexture; // linear, A channel
    // KHR_materials_anisotropy: the specular lobe stretched along a direction in the surface plane: the
    // tangent rotated by anisotropyRotation (radians, counter-clockwise) and by the texture's direction.
    // Absent (strength 0) without the extension.
    float anisotropyStrength = 0.0f;
    float anisotropyRotation = 0.0f;
    TextureRef anisotropyTexture; // linear: RG direction in [-1, 1] (tangent space), B strength
    bool hasAnisotropy() const { return anisotropyStrength > 0.0f; }

    // KHR_materials_iridescence: a thin film over the material, of index iridescenceIor and thickness
    // mix(minimum, maximum, thickness texture G) nanometres (the maximum without a texture). Absent
    // (factor 0) without the extension.
    float iridescenceFactor = 0.0f;
    TextureRef iridescenceTexture; // linear, R channel
    float iridescenceIor = 1.3f;
    float iridescenceThicknessMinimum = 100.0f;
    float iridescenceThicknessMaximum = 400.0f;
    TextureRef iridescenceThicknessTexture; // linear, G channel
    bool hasIridescence() const { return iridescenceFactor > 0.0f; }

    bool hasSheen() const {
        return sheenColorFactor.x > 0.0f || sheenColorFactor.y > 0.0f || sheenColorFactor.z > 0.0f;
    }

    // KHR_materials_ior
    float ior = 1.5f;
    // KHR_materials_specular
    float specularFactor = 1.0f;
    TextureRef specularTexture; // linear, A channel
    glm::vec3 specularColorFactor{1.0f};
    TextureRef specularColorTexture;    // sRGB, RGB
    bool usesSpecularExtension = false; // KHR_materials_specular or KHR_materials_ior present

    // KHR_materials_pbrSpecularGlossiness as the file gave it; already converted into the fields above
    // when the loader returns (SpecularGlossiness.h).
    std::optional<SpecularGlossiness> specularGlossiness;

    // emissiveFactor * emissiveStrength, per channel, saturating at the largest float and 0 where the
    // factor is 0 (an infinite strength must not make 0 * Inf = NaN).
    glm::vec3 emission() const {
        glm::vec3 e(0.0f);
        for (int c = 0; c < 3; ++c)
            if (emissiveFactor[c] > 0.0f)
                e[c] = static_cast<float>(std::min(static_cast<double>(emissiveFactor[c]) * emissiveStrength,
                                                   static_cast<double>(std::numeric_limits<float>::max())));
        return e;
    }

    // NACRE_materials_displacement: absent for every material without the extension.
    std::optional<Displacement> displacement;
    // NACRE_texture_procedural: baked into baseColorTexture / metallicRoughnessTexture at load.
    std::optional<ProceduralTexture> proceduralBaseColor;
    std::optional<ProceduralTexture> proceduralRoughness;
};

// ---- Geometry -------------------------------------------------------------------------------------

// One set of skin influences, JOINTS_n and WEIGHTS_n (glTF 2.0 §3.7.3.3): four joints (indices into
// the node's Skin::joints) and their weights per vertex. A primitive has at most two sets (8 influences).
struct SkinInfluences {
    std::vector<glm::u16vec4> joints;
    std::vector<glm::vec4> weights; // each vertex's weights over every set sum to 1 (normalized at load)
};
inline constexpr std::size_t MAX_INFLUENCE_SETS = 2;

// One morph target (glTF 2.0 §3.7.2.2): displacements added to the base attributes, times the
// target's weight. An attribute the target does not move is empty.
struct MorphTarget {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec3> tangents; // xyz only: the handedness does not morph
    glm::vec3 positionMin{0.0f};     // per-axis least and greatest position displacement (bounds)
    glm::vec3 positionMax{0.0f};
    float maxDisplacement = 0.0f; // the longest position displacement
    // Fills positionMin, positionMax and maxDisplacement from positions.
    void measure();
};

// What a primitive's indices draw (glTF 2.0 §3.7.2.1 modes, as lists): triangle strips and fans are
// converted to triangle lists at load, line loops and strips to line lists.
enum class Topology { Triangles, Lines, Points };

// One glTF mesh primitive, de-indexed from accessors into plain arrays (sparse accessors applied,
// normalized integers converted to float). Triangles, lines and points reach the renderer as lists.
struct Primitive {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;                // empty when the file has none (geometry/ fills them)
    std::vector<glm::vec4> tangents;               // xyz, w = handedness; empty when absent
    std::vector<std::vector<glm::vec2>> texCoords; // TEXCOORD_0, TEXCOORD_1, ...
    std::vector<glm::vec4> colors;                 // COLOR_0 as RGBA (RGB sources get A = 1); empty if absent
    std::vector<std::uint32_t> indices;            // triangle list; empty: non-indexed (every 3 vertices)
    int material = -1;                             // -1: the glTF default material
    // KHR_materials_variants: (variant, material) pairs, and the material the file gives the primitive
    // outside any variant (selectMaterialVariant switches `material` between them).
    std::vector<std::pair<int, int>> variantMaterials;
    int defaultMaterial = -1;
    std::vector<SkinInfluences> influences;  // JOINTS_n / WEIGHTS_n sets; empty: not skinned
    std::vector<MorphTarget> targets;        // morph targets; empty: none
    Topology topology = Topology::Triangles; // lines and points: never given generated normals

    glm::vec3 boundsMin{0.0f}; // object-space bounds of positions (from the data, not the accessor)
    glm::vec3 boundsMax{0.0f};

    std::size_t vertexCount() const { return positions.size(); }
    std::size_t triangleCount() const {
        return topology == Topology::Triangles ? (indices.empty() ? positions.size() : indices.size()) / 3
                                               : 0;
    }
    // Lines and points without NORMAL are drawn unlit (their color as it is), as glTF suggests.
    bool unlit() const { return topology != Topology::Triangles && normals.empty(); }
};

struct Mesh {
    std::string name;
    std::vector<Primitive> primitives;
    std::vector<double> weights; // default morph weights, one per target (zeros when the file has none)
};

// ---- Cameras and lights ---------------------------------------------------------------------------

struct Camera {
    enum class Type { Perspective, Orthographic };
    std::string name;
    Type type = Type::Perspective;
    // perspective
    float yfov = 0.8f;                // radians
    std::optional<float> aspectRatio; // absent: the image's aspect
    // orthographic
    float xmag = 1.0f;
    float ymag = 1.0f;
    float znear = 0.01f;
    std::optional<float> zfar; // absent (perspective only): infinite projection
};

// KHR_lights_punctual. Intensity is in candela (point, spot) or lux (directional).
struct Light {
    enum class Type { Directional, Point, Spot };
    std::string name;
    Type type = Type::Point;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    std::optional<float> range; // absent: infinite
    float innerConeAngle = 0.0f;
    float outerConeAngle = 0.7853981633974483f; // pi/4
    // Course attenuation 1/(kc + kl d + kq d^2), from extras {"nacre": {"attenuation": [kc, kl, kq]}}.
    // Absent: the physical inverse square law with the spec's range window.
    std::optional<glm::vec3> classicAttenuation;
};
// KHR_lights_punctual's rule for a spot light's cones, 0 <= inner < outer <= pi/2 (within 1e-6 of
// pi/2, for files that write it rounded), as the loader and the Python module check it.
bool validSpotCones(double innerConeAngle, double outerConeAngle);

// ---- Node hierarchy -------------------------------------------------------------------------------

struct Node {
    std::string name;
    glm::dmat4 local{1.0}; // TRS or matrix, composed in double (far from the origin stays exact)
    // The TRS properties local was composed from (glTF 2.0 §3.5.2), which animations replace;
    // hasMatrix: the file gave a matrix instead (animations may not target such a node, §3.11).
    glm::dvec3 translation{0.0};
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
    glm::dvec3 scale{1.0};
    bool hasMatrix = false;
    std::vector<int> children;
    int mesh = -1;
    int camera = -1;
    int light = -1;
    int skin = -1;
    std::vector<double> weights; // morph weights overriding the mesh's; empty: the mesh's own
    // EXT_mesh_gpu_instancing: the mesh drawn once per matrix (each its instance's TRS, applied after
    // the node's own transform: world = node world * instance); empty: drawn once.
    std::vector<glm::dmat4> instances;
    // local from translation, rotation and scale again (after an animation changed them).
    void composeLocal();
};

// glTF 2.0 §3.7.3: the joints of a skin and their inverse bind matrices (identity when the file has
// none). A vertex's position is sum_i w_i * world(joint_i) * inverseBind_i * p: the skinned node's own
// transform does not apply.
struct Skin {
    std::string name;
    std::vector<int> joints; // node indices
    std::vector<glm::dmat4> inverseBindMatrices;
    int skeleton = -1; // the common root, informative only
};

struct SceneRoots {
    std::string name;
    std::vector<int> nodes;
};

// ---- Flattened instances (one per node that references something), for one chosen glTF scene -------

struct MeshInstance {
    int node = -1;
    int mesh = -1;
    glm::dmat4 world{1.0};
    int skin = -1; // the node's skin; then world is unused for the vertices and skinMatrices apply
    // Per joint of the skin: world(joint) * inverseBind, in double (empty without a skin).
    std::vector<glm::dmat4> skinMatrices;
    std::vector<double> morphWeights; // the node's weights, or the mesh's; empty without targets
    // EXT_mesh_gpu_instancing: the node's instance this is (world includes its matrix); -1: not instanced.
    // Instances of one node come one after the other and draw as one instanced draw per primitive.
    int instance = -1;
};
struct CameraInstance {
    int node = -1;
    int camera = -1;
    glm::dmat4 world{1.0}; // the camera looks down -Z of this frame, +Y up (glTF 2.0 §3.10)
};
struct LightInstance {
    int node = -1;
    int light = -1;
    glm::dmat4 world{1.0}; // the light points down -Z of this frame (KHR_lights_punctual)
};

struct Scene {
    std::string sourcePath; // the file it was loaded from, for messages

    std::vector<Image> images;
    std::vector<Sampler> samplers;
    std::vector<Texture> textures;
    std::vector<Material> materials;
    std::vector<std::string> materialVariants; // KHR_materials_variants: the variants' names, in order
    std::vector<Mesh> meshes;
    std::vector<Camera> cameras;
    std::vector<Light> lights;
    std::vector<Node> nodes;
    std::vector<SceneRoots> scenes;
    int defaultScene = 0;
    std::vector<Skin> skins;
    std::vector<Animation> animations;

    std::vector<std::string> warnings; // optional extensions ignored, BLEND drawn opaque, ...
};

// The instances of one glTF scene: every node reachable from its roots, world transforms composed in
// double. Throws std::out_of_range with a message when sceneIndex is not a scene of the file.
struct FlatScene {
    int sceneIndex = 0;
    std::vector<MeshInstance> meshes;
    std::vector<CameraInstance> cameras; // in traversal order: the first is `--camera 0`
    std::vector<LightInstance> lights;
    glm::dvec3 boundsMin{0.0}; // world bounds of all mesh instances (empty scene: min > max)
    glm::dvec3 boundsMax{0.0};
};
FlatScene flatten(const Scene& scene, int sceneIndex);

// World bounds of one primitive of an instance as posed: the object box moved by the morph weights'
// displacement bounds, then through the instance's transform, or, when skinned, the union of each
// joint's box (`jointBoxes`, from jointBindBoxes) through that joint's skin matrix. Contains every
// vertex of the pose: a skinned vertex is a convex combination of the points its joints put it at.
struct JointBox {
    glm::dvec3 min{std::numeric_limits<double>::max()}, max{-std::numeric_limits<double>::max()};
    glm::dmat4 bindToMesh{1.0}; // inverse(inverseBind): skin matrix * this = the joint's world transform
};
void posedBounds(const Primitive& primitive, const MeshInstance& instance,
                 std::span<const JointBox> jointBoxes, glm::dvec3& boundsMin, glm::dvec3& boundsMax);
// Per joint of `skin`, the box of the primitive's base vertices it influences (weight > 0), in the
// joint's bind space (inverseBind * p). Morph displacements are added at pose time: each joint's world
// box widens by |M|_F * sum_k |w_k| * maxDisplacement_k (M its skin matrix), which bounds M * delta.
std::vector<JointBox> jointBindBoxes(const Primitive& primitive, const Skin& skin);

} // namespace nacre::scene
