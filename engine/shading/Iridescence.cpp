#include "shading/Iridescence.h"

#include "shading/Constants.h"

namespace nacre::shading {

using namespace glm;

// Each body below is, character for character, the one in shaders/include/iridescence.glsl.

// The XYZ sensitivities' Fourier transform at an optical path difference (nanometres), with each
// channel's phase shift, in linear sRGB (Rec. 709 primaries, D65): the README's evalSensitivity, its
// Gaussian fit's constants (amplitude, mean and variance per channel, and X's second lobe) named.
vec3 iridescenceSensitivity(float opticalPathDifference, vec3 shift) {
    float phase = 2.0f * PI * opticalPathDifference * 1.0e-9f;
    vec3 amplitude = vec3(5.4856e-13f, 4.4201e-13f, 5.2481e-13f);
    vec3 mean = vec3(1.6810e+06f, 1.7953e+06f, 2.2084e+06f);
    vec3 variance = vec3(4.3278e+09f, 9.3046e+09f, 6.6121e+09f);
    vec3 xyz =
        amplitude * sqrt(2.0f * PI * variance) * cos(mean * phase + shift) * exp(-(phase * phase) * variance);
    xyz.x += 9.7470e-14f * sqrt(2.0f * PI * 4.5282e+09f) * cos(2.2399e+06f * phase + shift.x) *
             exp(-4.5282e+09f * (phase * phase));
    xyz = xyz / 1.0685e-7f;
    return mat3(3.2404542f, -0.9692660f, 0.0556434f, -1.5371385f, 1.8760108f, -0.2040259f, -0.4985314f,
                0.0415560f, 1.0572252f) *
           xyz;
}

// The reflectance of a film of index filmIor and thickness (nm) between air (index 1) and a base of
// normal-incidence reflectance baseF0, at cosTheta1 in air. Schlick's approximation at each interface,
// the phase flips of a reflection onto a denser medium, total internal reflection (1), and the film's
// index taken to air's as its thickness goes to 0 (the README's smoothstep over [0, 0.03] nm).
vec3 iridescenceFresnel(float filmIor, float cosTheta1, float thickness, vec3 baseF0) {
    float ior = mix(1.0f, filmIor, smoothstep(0.0f, 0.03f, thickness));
    float sinTheta2Squared = (1.0f / (ior * ior)) * (1.0f - cosTheta1 * cosTheta1);
    float cosTheta2Squared = 1.0f - sinTheta2Squared;
    if (cosTheta2Squared < 0.0f) return vec3(1.0f);
    float cosTheta2 = sqrt(cosTheta2Squared);

    // Air to film: R12 (= R21), its transmission T121, and the phase of the reflection inside the film.
    float r0 = (ior - 1.0f) / (ior + 1.0f);
    float x1 = clamp(1.0f - cosTheta1, 0.0f, 1.0f);
    float R12 = r0 * r0 + (1.0f - r0 * r0) * (x1 * x1 * x1 * x1 * x1);
    float T121 = 1.0f - R12;
    float phi21 = ior < 1.0f ? 0.0f : PI;

    // Film to base: the base's index from its F0 (clamped short of 1, a perfect mirror), R23 and its
    // phase per channel.
    vec3 sqrtF0 = sqrt(clamp(baseF0, 0.0f, 0.9999f));
    vec3 baseIor = (1.0f + sqrtF0) / (1.0f - sqrtF0);
    vec3 r1 = (baseIor - ior) / (baseIor + ior);
    float x2 = clamp(1.0f - cosTheta2, 0.0f, 1.0f);
    vec3 R23 = r1 * r1 + (1.0f - r1 * r1) * (x2 * x2 * x2 * x2 * x2);
    vec3 phi23 = vec3(baseIor.x < ior ? PI : 0.0f, baseIor.y < ior ? PI : 0.0f, baseIor.z < ior ? PI : 0.0f);

    // The Airy sum: the order-0 term, then orders 1 and 2 with their spectral integrals.
    float opticalPathDifference = 2.0f * ior * thickness * cosTheta2;
    vec3 phi = vec3(phi21) + phi23;
    vec3 R123 = clamp(R12 * R23, 1e-5f, 0.9999f);
    vec3 r123 = sqrt(R123);
    vec3 Rs = (T121 * T121) * R23 / (1.0f - R123);
    vec3 reflectance = R12 + Rs;
    vec3 Cm = Rs - T121;
    Cm *= r123;
    reflectance += Cm * 2.0f * iridescenceSensitivity(opticalPathDifference, phi);
    Cm *= r123;
    reflectance += Cm * 2.0f * iridescenceSensitivity(2.0f * opticalPathDifference, 2.0f * phi);
    return max(reflectance, vec3(0.0f)); // the fit can leave the gamut
}

// The BrdfPoint of an iridescent material: its Fresnel ends mixed towards the film's reflectance by
// factor (iridescence factor x texture R; 0 leaves p as it is), the film of index filmIor and thickness
// (nm, 0: no film) on the dielectric base (F0 = dielectricF0) and on the metal base (F0 = base color).
// The specular weight scales the dielectric's film as it scales its Schlick ends.
BrdfPoint iridescentBrdfPoint(BrdfPoint p, MaterialInputs m, float factor, float filmIor, float thickness) {
    float k = thickness > 0.0f ? clamp(factor, 0.0f, 1.0f) : 0.0f;
    vec3 dielectricFilm = m.specularWeight * iridescenceFresnel(filmIor, p.NdotV, thickness, m.dielectricF0);
    vec3 metalFilm = iridescenceFresnel(filmIor, p.NdotV, thickness, m.baseColor);
    vec3 film = mix(dielectricFilm, metalFilm, clamp(m.metallic, 0.0f, 1.0f));
    BrdfPoint q = p;
    q.specularF0 = mix(p.specularF0, film, k);
    q.specularF90 = mix(p.specularF90, film, k);
    float dielectricFilmMax = maxOfComponents(dielectricFilm);
    q.dielectricF0 = mix(p.dielectricF0, vec3(dielectricFilmMax), k);
    q.dielectricF90 = mix(p.dielectricF90, dielectricFilmMax, k);
    return q;
}

// ibl.glsl's environmentTimesBrdf from a BrdfPoint's Fresnel ends and diffuse weight: the specular
// albedo F0 A + F90 B of the point's ends, and the diffuse lobe under 1 - max3 of the dielectric's
// (the same sum as environmentTimesBrdf for a point without a film; with one, the film's F_film A + F_film B
// as the per-light mix has it).
vec3 environmentTimesBrdfAt(BrdfPoint p, vec3 irradianceOverPi, vec3 prefilteredRadiance, vec2 dfg) {
    vec3 specularAlbedo = p.specularF0 * dfg.x + p.specularF90 * dfg.y;
    vec3 dielectricAlbedo = p.dielectricF0 * dfg.x + vec3(p.dielectricF90 * dfg.y);
    return prefilteredRadiance * specularAlbedo +
           (1.0f - maxOfComponents(dielectricAlbedo)) * (PI * p.diffuse) * irradianceOverPi;
}

} // namespace nacre::shading
