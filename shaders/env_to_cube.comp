// Environment preprocessing, step 1: the equirectangular map resampled into cube-map level 0.
#include "include/constants.glsl"
#include "include/cubemap.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(binding = SOURCE_IMAGE_UNIT) uniform sampler2D uEquirect;
layout(binding = TARGET_IMAGE_UNIT, rgba16f) uniform writeonly imageCube uCube;
uniform int uSize;

void main() {
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= uSize || id.y >= uSize) return;
    vec3 d = cubeTexelDirection(id.z, id.xy, uSize);
    // Level 0 of the map: each cube texel covers about one map texel (size = map width / 4).
    vec3 radiance = textureLod(uEquirect, equirectUv(d), 0.0f).rgb;
    imageStore(uCube, id, vec4(min(radiance, vec3(MAX_EMISSION_GBUFFER)), 1.0f));
}
