// White furnace: under uniform unit radiance from every direction, the reflected radiance is the
// directional albedo E(v) = integral over the hemisphere of brdfTimesCosine(v, l) dl. A BRDF that
// conserves energy has E(v) <= 1 for every v.
//
// The integral is estimated by one-sample multiple importance sampling (Veach 1997, §9.2.4) of two
// strategies chosen with probability 1/2 each: the GGX normal distribution (h with pdf D(h) N.H, then
// l = reflect(-v, h), pdf D N.H / (4 V.H)) for the specular lobe, and the cosine distribution for the
// diffuse lobe. Each sample weighs f cos / (0.5 pdf_ggx + 0.5 pdf_cos). The points are a Hammersley
// set (deterministic: the result does not change from run to run). Measured against two closed forms
// (Lambert: E = 1; GGX at alpha = 1, N.V = 1: D = 1/pi, V = 1 / (2 (N.L + 1)), E = 1 - ln 2) the
// integrator's error is below 0.3%, and 0.5% at the narrowest lobe; INTEGRATOR_TOLERANCE allows 1%.
//
// The glTF dielectric is NOT energy conserving at grazing view: fresnel_mix (glTF 2.0 Appendix B.3.4)
// weighs the diffuse lobe by 1 - F(V.H), with H the half vector of each light direction, while the
// specular lobe concentrated around the mirror direction reflects F close to 1 at grazing. A white
// dielectric reaches E = 1.07 at N.V = 0.4 and 1.87 at N.V = 1e-4 (docs/shading.md has the table). The
// test checks E <= 1 where the model keeps it (N.V >= 0.6) and bounds the excess elsewhere.

#include "HemisphereSampling.h"
#include "shading/Brdf.h"
#include "shading/Constants.h"

#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>

namespace nacre::shading {
namespace {

constexpr int SAMPLE_COUNT = 1 << 16;
constexpr double INTEGRATOR_TOLERANCE = 0.01;

using test::radicalInverse2;

double ggxDensity(double NdotH, double alpha) {
    const double a2 = alpha * alpha;
    const double f = NdotH * NdotH * (a2 - 1.0) + 1.0;
    return a2 / (M_PI * f * f);
}

// E(v) for the view at cos(theta_v) = NdotV, n = +z.
vec3 directionalAlbedo(const MaterialInputs& m, double NdotV) {
    const glm::dvec3 v(std::sqrt(1.0 - NdotV * NdotV), 0.0, NdotV);
    const double alpha = alphaFromPerceptualRoughness(m.perceptualRoughness);
    glm::dvec3 sum(0.0);
    for (int i = 0; i < SAMPLE_COUNT; ++i) {
        const double u1 = (i + 0.5) / SAMPLE_COUNT;
        const double u2 = radicalInverse2(static_cast<std::uint32_t>(i));
        const double phi = 2.0 * M_PI * u2;
        glm::dvec3 l;
        if (i % 2 == 0) { // GGX half vector (Walter et al. 2007, eq. 35-36)
            const double cosH = std::sqrt((1.0 - u1) / (1.0 + (alpha * alpha - 1.0) * u1));
            const double sinH = std::sqrt(std::max(0.0, 1.0 - cosH * cosH));
            const glm::dvec3 h(sinH * std::cos(phi), sinH * std::sin(phi), cosH);
            l = 2.0 * glm::dot(v, h) * h - v;
        } else { // cosine-weighted
            const double r = std::sqrt(u1);
            l = glm::dvec3(r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1.0 - u1)));
        }
        if (l.z <= 0.0) continue; // below the horizon: contributes 0
        const glm::dvec3 h = glm::normalize(v + l);
        const double pdfGgx = ggxDensity(h.z, alpha) * h.z / (4.0 * glm::dot(v, h));
        const double pdfCosine = l.z / M_PI;
        const glm::dvec3 f(brdfTimesCosine(m, vec3(0.0f, 0.0f, 1.0f), vec3(v), vec3(l)));
        sum += f / (0.5 * pdfGgx + 0.5 * pdfCosine);
    }
    return vec3(sum / static_cast<double>(SAMPLE_COUNT));
}

constexpr float ROUGHNESSES[] = {0.05f, 0.1f, 0.25f, 0.5f, 0.75f, 1.0f};
constexpr double VIEW_COSINES[] = {1.0, 0.7, 0.4, 0.2, 0.05, 1e-3};
// Below this N.V, the glTF dielectric's albedo exceeds 1 (see the header comment).
constexpr double MIN_ENERGY_CONSERVING_N_DOT_V = 0.6;
// The largest white-dielectric albedo measured at any N.V and roughness (1.875, at N.V = 1e-4,
// roughness 0), rounded up: an excess beyond it means the BRDF changed.
constexpr double MAX_GRAZING_DIELECTRIC_ALBEDO = 1.9;

TEST(WhiteFurnaceTest, IntegratorReproducesLambert) {
    MaterialInputs lambert; // specularWeight 0: pure baseColor / pi, albedo = baseColor exactly
    lambert.baseColor = vec3(1.0f);
    lambert.metallic = 0.0f;
    lambert.specularWeight = 0.0f;
    for (float roughness : ROUGHNESSES) {
        lambert.perceptualRoughness = roughness;
        for (double NdotV : VIEW_COSINES) EXPECT_NEAR(directionalAlbedo(lambert, NdotV).x, 1.0, 3e-3);
    }
}

TEST(WhiteFurnaceTest, IntegratorReproducesTheRoughMetalClosedForm) {
    MaterialInputs metal;
    metal.baseColor = vec3(1.0f);
    metal.metallic = 1.0f;
    metal.perceptualRoughness = 1.0f;
    EXPECT_NEAR(directionalAlbedo(metal, 1.0).x, 1.0 - std::log(2.0), 3e-3);
}

TEST(WhiteFurnaceTest, WhiteMetalReflectsAtMostAllEnergy) {
    MaterialInputs metal;
    metal.baseColor = vec3(1.0f);
    metal.metallic = 1.0f;
    for (float roughness : ROUGHNESSES) {
        metal.perceptualRoughness = roughness;
        for (double NdotV : VIEW_COSINES) {
            const float albedo = directionalAlbedo(metal, NdotV).x;
            EXPECT_LE(albedo, 1.0 + INTEGRATOR_TOLERANCE) << "roughness " << roughness << " N.V " << NdotV;
            // Single-scattering GGX loses energy with roughness (down to 1 - ln 2 = 0.31), but a smooth
            // mirror keeps nearly all: a test that only checked <= 1 would pass for a BRDF that is zero.
            if (roughness <= 0.1f && NdotV >= 0.2) {
                EXPECT_GT(albedo, 0.99f) << "N.V " << NdotV;
            }
            EXPECT_GT(albedo, 0.3f) << "roughness " << roughness << " N.V " << NdotV;
        }
    }
}

TEST(WhiteFurnaceTest, WhiteDielectricReflectsAtMostAllEnergy) {
    MaterialInputs dielectric;
    dielectric.baseColor = vec3(1.0f);
    dielectric.metallic = 0.0f;
    dielectric.dielectricF0 = dielectricF0FromIor(1.5f, vec3(1.0f));
    for (float roughness : ROUGHNESSES) {
        dielectric.perceptualRoughness = roughness;
        for (double NdotV : VIEW_COSINES) {
            const float albedo = directionalAlbedo(dielectric, NdotV).x;
            const double bound = NdotV >= MIN_ENERGY_CONSERVING_N_DOT_V ? 1.0 + INTEGRATOR_TOLERANCE
                                                                        : MAX_GRAZING_DIELECTRIC_ALBEDO;
            EXPECT_LE(albedo, bound) << "roughness " << roughness << " N.V " << NdotV;
            EXPECT_GT(albedo, 0.95f) << "roughness " << roughness << " N.V " << NdotV;
        }
    }
}

} // namespace
} // namespace nacre::shading
