// KHR_materials_clearcoat's CPU twin (shading/Clearcoat.h), held to the extension's definitions:
//  - no coat (factor 0) is exactly the base: every light's response, and no environment share;
//  - the coat's lobe is clearcoat F_Schlick(0.04, 1, V.H) V_SmithGGXCorrelated D_GGX (N_c.L), computed
//    here another way (an explicit half vector and BrdfTerms' functions);
//  - the base keeps 1 - clearcoat F_c(N_c.V);
//  - white furnace: over a white Lambertian base (specular weight 0, whose directional albedo is 1
//    exactly), the coated albedo (1 - clearcoat F_c(N.V)) + E_coat(v) stays within the bound stated
//    below; a coat alone (black base) reflects at most 1;
//  - finite and non-negative on the stiff cases (grazing view and light, roughness 0, the coat's
//    normal facing away from the view).
#include "shading/Clearcoat.h"

#include "HemisphereSampling.h"
#include "shading/Constants.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>

namespace nacre::shading {
namespace {

const vec3 N(0.0f, 0.0f, 1.0f);

using test::direction;
using test::radicalInverse2;

MaterialInputs base() {
    MaterialInputs m;
    m.baseColor = vec3(0.7f, 0.3f, 0.2f);
    m.metallic = 0.0f;
    m.perceptualRoughness = 0.5f;
    return m;
}

TEST(ClearcoatTest, NoCoatIsExactlyTheBase) {
    for (float cv : {1.0f, 0.6f, 0.1f})
        for (float cl : {1.0f, 0.5f, 0.05f}) {
            const vec3 v = direction(cv, 0.0f), l = direction(cl, 2.0f);
            const BrdfPoint p = prepareBrdfPoint(base(), N, v);
            const CoatPoint c = prepareCoatPoint(0.0f, 0.2f, N, v);
            EXPECT_EQ(c.baseWeight, 1.0f);
            EXPECT_EQ(coatTimesCosineAt(c, l), 0.0f);
            EXPECT_EQ(coatedBrdfTimesCosineAt(p, c, l), brdfTimesCosineAt(p, l));
            EXPECT_EQ(coatEnvironmentTimesBrdf(c, vec3(5.0f), vec2(0.9f, 0.1f)), vec3(0.0f));
        }
}

TEST(ClearcoatTest, LobeIsFresnelTimesSmithTimesGgx) {
    for (float roughness : {0.3f, 0.6f, 1.0f})
        for (float weight : {0.4f, 1.0f})
            for (float cv : {1.0f, 0.7f, 0.2f})
                for (float cl : {0.9f, 0.5f, 0.15f})
                    for (float phi : {0.0f, 1.0f, 3.0f}) {
                        const vec3 v = direction(cv, 0.3f), l = direction(cl, phi);
                        const CoatPoint c = prepareCoatPoint(weight, roughness, N, v);
                        const vec3 h = normalize(v + l);
                        const float alpha = alphaFromPerceptualRoughness(roughness);
                        const float expected = weight *
                                               F_Schlick(vec3(CLEARCOAT_F0), vec3(1.0f), dot(v, h)).x *
                                               V_SmithGGXCorrelated(dot(N, v), dot(N, l), alpha) *
                                               D_GGX(dot(N, h), alpha) * dot(N, l);
                        EXPECT_NEAR(coatTimesCosineAt(c, l), expected, 2e-5f * std::max(1.0f, expected))
                            << "roughness " << roughness << " N.V " << cv << " N.L " << cl << " phi " << phi;
                    }
}

TEST(ClearcoatTest, BaseKeepsOneMinusTheCoatsFresnelAtTheView) {
    for (float cv : {1.0f, 0.5f, 0.05f}) {
        const CoatPoint c = prepareCoatPoint(0.75f, 0.1f, N, direction(cv, 0.0f));
        const float fresnel = CLEARCOAT_F0 + (1.0f - CLEARCOAT_F0) * std::pow(1.0f - cv, 5.0f);
        EXPECT_NEAR(c.baseWeight, 1.0f - 0.75f * fresnel, 1e-6f);
    }
    EXPECT_NEAR(clearcoatFresnel(1.0f), 0.04f, 1e-7f); // normal incidence: F0 of ior 1.5
    EXPECT_NEAR(clearcoatFresnel(0.0f), 1.0f, 1e-7f);  // grazing: F90
}

// E_coat(v) = integral of coatTimesCosineAt over the hemisphere, by GGX importance sampling of the half
// vector (pdf of l: D N.H / (4 V.H)) over a Hammersley set of 2^16 points.
double coatAlbedo(float weight, float roughness, float NdotV) {
    constexpr int SAMPLES = 1 << 16;
    const vec3 v = direction(NdotV, 0.0f);
    const CoatPoint c = prepareCoatPoint(weight, roughness, N, v);
    const double alpha = std::max(double(alphaFromPerceptualRoughness(roughness)),
                                  double(MIN_PERCEPTUAL_ROUGHNESS) * MIN_PERCEPTUAL_ROUGHNESS);
    double sum = 0.0;
    for (int i = 0; i < SAMPLES; ++i) {
        const double u1 = (i + 0.5) / SAMPLES, u2 = radicalInverse2(std::uint32_t(i));
        const double cosH = std::sqrt((1.0 - u1) / (1.0 + (alpha * alpha - 1.0) * u1));
        const vec3 h = direction(float(cosH), float(2.0 * M_PI * u2));
        const float VdotH = dot(v, h);
        if (VdotH <= 0.0f) continue;
        const vec3 l = 2.0f * VdotH * h - v;
        if (l.z <= 0.0f) continue;
        const double pdf = double(D_GGX(h.z, float(alpha))) * h.z / (4.0 * VdotH);
        sum += coatTimesCosineAt(c, l) / pdf;
    }
    return sum / SAMPLES;
}

// The extension's layering keeps energy: over a white Lambertian base the coated albedo measured
// (2^16 samples) is at most 1.0003, over N.V in [0.05, 1] and coat roughness in [0.05, 1];
// ALBEDO_BOUND allows 1 % for the integrator (WhiteFurnaceTest measured its error below 0.5 %). It
// loses energy instead where the coat is rough and the view grazing (0.28 at roughness 1 and N.V 0.05):
// the base gives up F_c(N.V) while a single-scattering GGX lobe reflects less than F_c (the light it
// scatters more than once is missing, as in the base's own lobe; docs/shading.md). At normal incidence
// and up to 45 degrees the loss is at most 5 % (COATED_ALBEDO_FLOOR).
constexpr double ALBEDO_BOUND = 1.01;
constexpr double COATED_ALBEDO_FLOOR = 0.95;

TEST(ClearcoatTest, WhiteFurnaceOverAWhiteLambertianBase) {
    double largest = 0.0;
    for (float roughness : {0.05f, 0.2f, 0.5f, 1.0f})
        for (float NdotV : {1.0f, 0.7f, 0.4f, 0.2f, 0.05f}) {
            const CoatPoint c = prepareCoatPoint(1.0f, roughness, N, direction(NdotV, 0.0f));
            const double coat = coatAlbedo(1.0f, roughness, NdotV);
            EXPECT_LE(coat, 1.0 + 1e-2) << "a coat alone reflects more than it receives";
            EXPECT_GT(coat, 0.0);
            const double coated = c.baseWeight * 1.0 + coat; // the white Lambertian base's albedo is 1
            largest = std::max(largest, coated);
            EXPECT_LE(coated, ALBEDO_BOUND) << "roughness " << roughness << " N.V " << NdotV;
            if (NdotV >= 0.7f) {
                EXPECT_GT(coated, COATED_ALBEDO_FLOOR) << "roughness " << roughness << " N.V " << NdotV;
            }
            std::printf("[ clearcoat ] roughness %.2f N.V %.2f: coat %.4f, coated %.4f\n", roughness, NdotV,
                        coat, coated);
        }
    std::printf("[ clearcoat ] largest coated albedo over a white Lambertian base: %.4f\n", largest);
}

TEST(ClearcoatTest, StiffCasesStayFiniteAndNonNegative) {
    const vec3 views[] = {N, direction(1e-4f, 0.0f), direction(0.0f, 1.0f), -N};
    const vec3 lights[] = {N, direction(1e-4f, 2.0f), direction(0.0f, 3.0f), -N, direction(0.5f, 0.0f)};
    for (float roughness : {0.0f, 1e-3f, 1.0f})
        for (const vec3& v : views)
            for (const vec3& l : lights) {
                const CoatPoint c = prepareCoatPoint(1.0f, roughness, N, v);
                const float lobe = coatTimesCosineAt(c, l);
                EXPECT_TRUE(std::isfinite(lobe) && lobe >= 0.0f) << roughness;
                EXPECT_TRUE(std::isfinite(c.baseWeight) && c.baseWeight >= 0.0f && c.baseWeight <= 1.0f);
                const vec3 coated = coatedBrdfTimesCosineAt(prepareBrdfPoint(base(), N, v), c, l);
                for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(coated[k]) && coated[k] >= 0.0f);
            }
}

} // namespace
} // namespace nacre::shading
