// Specular anti-aliasing (docs/antialiasing.md; off by default, --specular-aa on): a pixel averages
// the BRDF over the normals its footprint holds; one shading normal with the material's roughness
// makes a highlight narrower than the pixel flicker in and out. The roughness is widened by the
// normals' variance within the pixel, from two sources. CPU twin, body for body:
// engine/shading/SpecularAntialiasing.cpp.
//
// GGX alpha = perceptual roughness^2; both terms add to alpha^2 (a slope variance: a Beckmann or GGX
// lobe of roughness alpha has slopes of variance alpha^2 / 2 per axis, so adding two spreads adds their
// alpha^2), and the result is clamped to alpha = 1.
#include "include/constants.glsl"

// The interpolated (geometric) normal's screen-space derivatives (Tokuyoshi and Kaplanyan 2019,
// eq. 10 and Listing 1): 2 sigma^2 (|dn/dx|^2 + |dn/dy|^2), at most SPECULAR_AA_THRESHOLD.
float geometricRoughnessKernel(vec3 dndx, vec3 dndy) {
    float variance = SPECULAR_AA_PIXEL_VARIANCE * (dot(dndx, dndx) + dot(dndy, dndy));
    return min(2.0f * variance, SPECULAR_AA_THRESHOLD);
}

// A normal map's mip-averaged texel: the decoded vector's length r (before normalization) fits a von
// Mises-Fisher lobe of concentration kappa = (3r - r^3) / (1 - r^2) (Banerjee et al. 2005's estimate,
// used for normal maps by Han et al. 2007); near its axis a vMF lobe is a Gaussian of angular variance
// 1/kappa per axis, which is alpha^2 / 2: alpha^2 += 2 / kappa. The map's scale multiplies the
// tangent-space slopes, so their variance by scale^2. The map's texels are unit at its base level
// (render/UnitNormalTexels.h).
float normalMapRoughnessKernel(float averagedLength, float scale) {
    float r = min(averagedLength + NORMAL_MAP_LENGTH_NOISE, 1.0f);
    if (r >= 1.0f) return 0.0f;
    float kappa = (3.0f * r - r * r * r) / (1.0f - r * r);
    return 2.0f / kappa * scale * scale;
}

// The perceptual roughness whose alpha^2 is the material's plus `kernel`.
float specularAntialiasedRoughness(float perceptualRoughness, float kernel) {
    float alpha = perceptualRoughness * perceptualRoughness;
    return sqrt(sqrt(clamp(alpha * alpha + kernel, 0.0f, 1.0f)));
}
