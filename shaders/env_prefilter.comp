// Environment preprocessing, step 2: one level of the GGX-prefiltered cube map, for the perceptual
// roughness of that level. The radiance is integrated with N = V = R (the split-sum assumption, Karis
// 2013) by importance sampling GGX, each sample read from the source cube at the mip level whose
// texel matches the sample's solid angle (filtered importance sampling, Krivanek & Colbert 2008), so
// that 64 samples give a smooth result. CPU reference: environment::prefilteredRadianceReference.
#include "include/constants.glsl"
#include "include/brdf.glsl"
#include "include/cubemap.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(binding = SOURCE_IMAGE_UNIT) uniform samplerCube uSource;
layout(binding = TARGET_IMAGE_UNIT, rgba16f) uniform writeonly imageCube uTarget;
uniform int uSize;             // this level's face size
uniform int uSourceSize;       // level 0's face size
uniform float uRoughness;      // perceptual
uniform int uSamples;

vec2 hammersley(uint i, uint count) {
    uint bits = bitfieldReverse(i);
    return vec2(float(i) / float(count), float(bits) * 2.3283064365386963e-10f);
}

void main() {
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= uSize || id.y >= uSize) return;
    vec3 n = cubeTexelDirection(id.z, id.xy, uSize);
    vec3 tangent = abs(n.z) < 0.999f ? normalize(cross(vec3(0.0f, 0.0f, 1.0f), n)) : vec3(1.0f, 0.0f, 0.0f);
    vec3 bitangent = cross(n, tangent);
    float alpha = alphaFromPerceptualRoughness(uRoughness);
    float texelSolidAngle = 4.0f * PI / (6.0f * float(uSourceSize * uSourceSize));
    vec3 sum = vec3(0.0f);
    float weight = 0.0f;
    for (int i = 0; i < uSamples; ++i) {
        vec2 xi = hammersley(uint(i), uint(uSamples));
        float phi = 2.0f * PI * xi.y;
        float cosTheta = sqrt((1.0f - xi.x) / (1.0f + (alpha * alpha - 1.0f) * xi.x));
        float sinTheta = sqrt(max(0.0f, 1.0f - cosTheta * cosTheta));
        vec3 h = tangent * (sinTheta * cos(phi)) + bitangent * (sinTheta * sin(phi)) + n * cosTheta;
        vec3 l = 2.0f * dot(n, h) * h - n;
        float NdotL = dot(n, l);
        if (NdotL <= 0.0f) continue;
        // pdf of l = D(h) N.H / (4 V.H) = D(h) / 4 with N = V; the sample covers 1 / (N pdf) sr.
        float pdf = D_GGX(cosTheta, alpha) * 0.25f;
        float sampleSolidAngle = 1.0f / (float(uSamples) * pdf + 1e-6f);
        float lod = max(0.5f * log2(sampleSolidAngle / texelSolidAngle), 0.0f);
        sum += textureLod(uSource, l, lod).rgb * NdotL;
        weight += NdotL;
    }
    imageStore(uTarget, id, vec4(weight > 0.0f ? sum / weight : vec3(0.0f), 1.0f));
}
