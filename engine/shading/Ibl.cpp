#include "shading/Ibl.h"

#include "shading/BrdfTerms.h"
#include "shading/Constants.h"

#include <cmath>

namespace nacre::shading {

using namespace glm;

// The body below is, character for character, the one in shaders/include/ibl.glsl.

vec3 environmentTimesBrdf(MaterialInputs m, vec3 irradianceOverPi, vec3 prefilteredRadiance, vec2 dfg) {
    vec3 dielectricAlbedo = m.specularWeight * m.dielectricF0 * dfg.x + vec3(m.specularWeight * dfg.y);
    vec3 metalAlbedo = m.baseColor * dfg.x + vec3(dfg.y);
    vec3 dielectric = prefilteredRadiance * dielectricAlbedo +
                      (1.0f - maxOfComponents(dielectricAlbedo)) * m.baseColor * irradianceOverPi;
    vec3 metal = prefilteredRadiance * metalAlbedo;
    return mix(dielectric, metal, clamp(m.metallic, 0.0f, 1.0f));
}

vec2 hammersley(unsigned i, unsigned count) {
    unsigned bits = i;
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return vec2(float(i) / float(count), float(bits) * 2.3283064365386963e-10f);
}

vec3 importanceSampleGgx(vec2 xi, float alpha) {
    // Walter et al. 2007: cos^2(theta_h) = (1 - u) / (1 + (alpha^2 - 1) u), for pdf D(h) N.H.
    float phi = 2.0f * PI * xi.y;
    float cosTheta = std::sqrt((1.0f - xi.x) / (1.0f + (alpha * alpha - 1.0f) * xi.x));
    float sinTheta = std::sqrt(max(0.0f, 1.0f - cosTheta * cosTheta));
    return vec3(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta);
}

vec2 integrateDfg(float NdotV, float perceptualRoughness, int samples) {
    NdotV = max(NdotV, MIN_N_DOT_V);
    const float alpha = alphaFromPerceptualRoughness(perceptualRoughness);
    const vec3 v(std::sqrt(1.0f - NdotV * NdotV), 0.0f, NdotV);
    double a = 0.0, b = 0.0;
    for (int i = 0; i < samples; ++i) {
        const vec3 h =
            importanceSampleGgx(hammersley(static_cast<unsigned>(i), static_cast<unsigned>(samples)), alpha);
        const vec3 l = 2.0f * dot(v, h) * h - v;
        const float NdotL = l.z, NdotH = max(h.z, 0.0f), VdotH = max(dot(v, h), 0.0f);
        if (NdotL <= 0.0f || NdotH <= 0.0f) continue;
        // f_spec cos / pdf with pdf = D N.H / (4 V.H): V 4 V.H N.L / N.H (D cancels).
        const double weight = V_SmithGGXCorrelated(NdotV, NdotL, alpha) * 4.0f * VdotH * NdotL / NdotH;
        const double fresnel = std::pow(1.0 - VdotH, 5.0);
        a += (1.0 - fresnel) * weight;
        b += fresnel * weight;
    }
    return vec2(static_cast<float>(a / samples), static_cast<float>(b / samples));
}

std::vector<vec2> computeDfgTable(int size, int samples) {
    std::vector<vec2> table(static_cast<std::size_t>(size * size));
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i)
            table[static_cast<std::size_t>(j * size + i)] =
                integrateDfg((static_cast<float>(i) + 0.5f) / static_cast<float>(size),
                             (static_cast<float>(j) + 0.5f) / static_cast<float>(size), samples);
    return table;
}

} // namespace nacre::shading
