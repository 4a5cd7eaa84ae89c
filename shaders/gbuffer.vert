// G-buffer pass, vertex stage: object space -> camera-relative world space -> clip space.
// Positions are camera-relative (the eye at the origin): the CPU composes model and view
// translation in double, so objects far from the world origin keep their precision.
// Motion (docs/motion.md): morph targets first, then the skin (glTF 2.0 §3.7.2.2, §3.7.3).
#include "include/gbuffer_layout.glsl"
#if defined(HAS_SKIN) || defined(HAS_MORPH) || defined(HAS_INSTANCES)
#include "include/constants.glsl"
#endif

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
#ifdef HAS_TANGENTS
layout(location = 2) in vec4 aTangent;
#endif
#ifdef HAS_UV0
layout(location = 3) in vec2 aTexCoord0;
#endif
#ifdef HAS_UV1
layout(location = 4) in vec2 aTexCoord1;
#endif
#ifdef HAS_COLOR0
layout(location = 5) in vec4 aColor0;
#endif
#ifdef HAS_SKIN
layout(location = 6) in uvec4 aJoints0;
layout(location = 7) in vec4 aWeights0;
#ifdef HAS_SKIN_8
layout(location = 8) in uvec4 aJoints1;
layout(location = 9) in vec4 aWeights1;
#endif
// Per joint of this draw's skin, world(joint) * inverseBind with the eye's translation taken out,
// composed in double on the CPU (the block is bound at the draw's range).
layout(std140, binding = SKIN_MATRICES_BLOCK) uniform SkinMatrices {
    mat4 skinMatrices[MAX_SKIN_JOINTS];
};
#endif
#ifdef HAS_MORPH
// Displacements, uMorphTexels texels per (target, vertex): position, then normal and tangent where
// the primitive's targets move them (uMorphNormalTexel, uMorphTangentTexel: their texel, -1: none).
layout(binding = MORPH_DELTAS_UNIT) uniform samplerBuffer uMorphDeltas;
// The draw's targets with a non-zero weight, (target index, weight), uMorphCount of them from uMorphBase.
// Two pairs a vec4 (std140 pads a vec2 array to 16 bytes an element); the block is bound at the draw's range.
layout(std140, binding = MORPH_WEIGHTS_BLOCK) uniform MorphWeights {
    vec4 morphPairs[MAX_MORPH_TARGETS / 2];
};
uniform int uMorphCount;
uniform int uMorphVertexCount;
uniform int uMorphTexels;
uniform int uMorphNormalTexel;
uniform int uMorphTangentTexel;
#endif

#ifdef HAS_INSTANCES
// EXT_mesh_gpu_instancing: per instance, node world * instance matrix with the eye's translation taken
// out (composed in double on the CPU); this draw's instances start at uInstanceBase.
layout(std430, binding = INSTANCE_MATRICES_BINDING) readonly buffer InstanceMatrices {
    mat4 instanceMatrices[];
};
uniform int uInstanceBase;
#endif

uniform mat4 uModelRelative;   // object -> camera-relative world (unused when skinned or instanced)
uniform mat3 uNormalMatrix;    // inverse transpose of uModelRelative's 3x3
uniform mat4 uViewProjection;  // camera-relative world -> clip (rotation and projection only)

out vec3 vPosition;
out vec3 vNormal;
#ifdef HAS_TANGENTS
out vec4 vTangent;
#endif
#ifdef HAS_UV0
out vec2 vTexCoord0;
#endif
#ifdef HAS_UV1
out vec2 vTexCoord1;
#endif
#ifdef HAS_COLOR0
out vec4 vColor0;
#endif

void main() {
    vec3 objectPosition = aPosition;
    vec3 objectNormal = aNormal;
#ifdef HAS_TANGENTS
    vec3 objectTangent = aTangent.xyz;
#endif
#ifdef HAS_MORPH
    // Only the targets with a non-zero weight are in the list: a mesh of many targets of which a few
    // move costs only those few.
    for (int i = 0; i < uMorphCount; ++i) {
        vec4 pair = morphPairs[i >> 1];
        vec2 entry = (i & 1) == 0 ? pair.xy : pair.zw;
        int first = (int(entry.x) * uMorphVertexCount + gl_VertexID) * uMorphTexels;
        objectPosition += entry.y * texelFetch(uMorphDeltas, first).xyz;
        if (uMorphNormalTexel >= 0) objectNormal += entry.y * texelFetch(uMorphDeltas, first + uMorphNormalTexel).xyz;
#ifdef HAS_TANGENTS
        if (uMorphTangentTexel >= 0)
            objectTangent += entry.y * texelFetch(uMorphDeltas, first + uMorphTangentTexel).xyz;
#endif
    }
#endif
#if defined(HAS_SKIN) || defined(HAS_INSTANCES)
#ifdef HAS_SKIN
    // The weighted sum of the joints' matrices (linear blend skinning, glTF 2.0 §3.7.3.3); the weights
    // sum to 1 (normalized at load).
    // The weights are sorted, greatest first, at load (scene/SkinInfluences): the loop stops at the first
    // zero, so that a vertex pays only for the joints that move it.
    mat4 skin = aWeights0.x * skinMatrices[aJoints0.x];
    for (int i = 1; i < 4 && aWeights0[i] > 0.0; ++i) skin += aWeights0[i] * skinMatrices[aJoints0[i]];
#ifdef HAS_SKIN_8
    for (int i = 0; i < 4 && aWeights1[i] > 0.0; ++i) skin += aWeights1[i] * skinMatrices[aJoints1[i]];
#endif
#else
    mat4 skin = instanceMatrices[uInstanceBase + gl_InstanceID];
#endif
    vec4 position = skin * vec4(objectPosition, 1.0);
    // Normals by the cofactor matrix (det(M) times M's inverse transpose: no inverse per vertex), its
    // sign restored so that a mirroring blend keeps the normal outward; the fragment stage normalizes.
    mat3 linear = mat3(skin);
    mat3 cofactor = mat3(cross(linear[1], linear[2]), cross(linear[2], linear[0]), cross(linear[0], linear[1]));
    vNormal = (dot(linear[0], cofactor[0]) < 0.0 ? -1.0 : 1.0) * (cofactor * objectNormal);
#ifdef HAS_TANGENTS
    vTangent = vec4(linear * objectTangent, aTangent.w);
#endif
#else
    vec4 position = uModelRelative * vec4(objectPosition, 1.0);
    vNormal = uNormalMatrix * objectNormal;
#ifdef HAS_TANGENTS
    // Tangents transform with the model matrix (they lie in the surface); w keeps the handedness.
    vTangent = vec4(mat3(uModelRelative) * objectTangent, aTangent.w);
#endif
#endif
    vPosition = position.xyz;
#ifdef HAS_UV0
    vTexCoord0 = aTexCoord0;
#endif
#ifdef HAS_UV1
    vTexCoord1 = aTexCoord1;
#endif
#ifdef HAS_COLOR0
    vColor0 = aColor0;
#endif
    gl_Position = uViewProjection * position;
}
