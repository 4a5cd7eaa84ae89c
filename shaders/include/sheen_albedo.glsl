#ifndef NACRE_SHEEN_ALBEDO_GLSL
#define NACRE_SHEEN_ALBEDO_GLSL
// The sheen lobe's directional albedo E(N.V, r) (engine/shading/SheenAlbedo.h computes the table,
// render::GpuScene uploads it with a sheen material, R32F, GL_LINEAR, clamped to the edge). The CPU side
// of this lookup is shading::sheenAlbedo, the same bilinear interpolation of the same table.
layout(binding = SHEEN_ALBEDO_UNIT) uniform sampler2D uSheenAlbedo;

// roughness: the clamped sheen roughness (SheenPoint.roughness).
float sheenAlbedo(float cosine, float roughness) {
    return texture(uSheenAlbedo, vec2(cosine, roughness)).r;
}

#endif  // NACRE_SHEEN_ALBEDO_GLSL
