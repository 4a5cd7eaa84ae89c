// KHR_materials_sheen's CPU twin (shading/Sheen.h, SheenAlbedo.h), held to the extension's definitions:
//  - D_Charlie is a normalized microfacet distribution: the integral of D (N.H) over the hemisphere of
//    half vectors is 1, at every roughness shaded;
//  - the lobe is sheenColor D_Charlie V_Sheen (N.L), computed here another way (an explicit half vector,
//    Lambda from Estevez and Kulla's published coefficients at alpha = 0 and 1);
//  - the albedo table E: the midpoint rule it uses agrees with a 16x finer one, and with an independent
//    Monte Carlo integral (a Hammersley set of 2^16 directions, uniform over the hemisphere) of the
//    shaded lobe at points between the table's texels, read by the GPU's bilinear lookup;
//  - no sheen (color 0) is exactly the base;
//  - white furnace: over a white Lambertian base (albedo 1 exactly), the sheened albedo
//    E_sheen(v) + (1 - max3(c) E(N.V)) stays within the bound stated below;
//  - finite and non-negative on the stiff cases (grazing view and light, roughness 0 and 1).
#include "shading/Sheen.h"

#include "HemisphereSampling.h"
#include "shading/Constants.h"
#include "shading/SheenAlbedo.h"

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

// A white Lambertian surface: specular weight 0 leaves the diffuse lobe alone, of albedo 1.
MaterialInputs whiteLambert() {
    MaterialInputs m;
    m.baseColor = vec3(1.0f);
    m.metallic = 0.0f;
    m.perceptualRoughness = 1.0f;
    m.dielectricF0 = vec3(0.0f);
    m.specularWeight = 0.0f;
    return m;
}

SheenPoint sheenAt(vec3 color, float roughness, const BrdfPoint& p) {
    const float r = std::clamp(roughness, MIN_SHEEN_ROUGHNESS, 1.0f);
    return prepareSheenPoint(color, roughness, p, sheenAlbedo(p.NdotV, r));
}

// Uniform directions over the hemisphere about +z (pdf 1 / (2 pi)): polar cosine i / count, azimuth
// from the radical inverse.
template <typename F> double hemisphereIntegral(F f, std::uint32_t count) {
    double sum = 0.0;
    for (std::uint32_t i = 0; i < count; ++i) {
        const float cosTheta = (static_cast<float>(i) + 0.5f) / static_cast<float>(count);
        const float phi = static_cast<float>(2.0 * PI * radicalInverse2(i));
        sum += f(direction(cosTheta, phi));
    }
    return sum * 2.0 * PI / count;
}

TEST(SheenTest, CharlieDistributionIsNormalized) {
    for (float roughness : {MIN_SHEEN_ROUGHNESS, 0.2f, 0.5f, 1.0f}) {
        const float alpha = roughness * roughness;
        // integral of D(h) (N.H) dh over theta_h in [0, pi/2]: D depends on theta_h alone.
        const int steps = 200000;
        double sum = 0.0;
        for (int i = 0; i < steps; ++i) {
            const double theta = (i + 0.5) * 0.5 * PI / steps;
            sum += D_Charlie(static_cast<float>(std::cos(theta)), alpha) * std::cos(theta) * std::sin(theta);
        }
        EXPECT_NEAR(sum * 2.0 * PI * 0.5 * PI / steps, 1.0, 1e-4) << "roughness " << roughness;
    }
}

TEST(SheenTest, LambdaIsEstevezKullasFit) {
    // Their Table 1 at r = 0 (alpha 0) and r = 1: L(x) = a / (1 + b x^c) + d x + e.
    const auto fit = [](double x, double a, double b, double c, double d, double e) {
        return a / (1.0 + b * std::pow(x, c)) + d * x + e;
    };
    for (float x : {0.05f, 0.3f, 0.5f, 0.9f}) {
        EXPECT_NEAR(lambdaSheenNumericHelper(x, 0.0f), fit(x, 25.3245, 3.32435, 0.16801, -1.27393, -4.85967),
                    1e-4);
        EXPECT_NEAR(lambdaSheenNumericHelper(x, 1.0f), fit(x, 21.5473, 3.82987, 0.19823, -1.97760, -4.32054),
                    1e-4);
    }
    // Lambda: exp(L(x)) below x = 0.5, exp(2 L(0.5) - L(1 - x)) above (their eq. 3), continuous where the
    // mirrored fit takes over.
    for (float alpha : {0.01f, 0.25f, 1.0f}) {
        const float half = lambdaSheenNumericHelper(0.5f, alpha);
        for (float x : {0.05f, 0.3f, 0.49f})
            EXPECT_NEAR(lambdaSheen(x, alpha, half), std::exp(lambdaSheenNumericHelper(x, alpha)),
                        1e-5f * lambdaSheen(x, alpha, half));
        for (float x : {0.5f, 0.7f, 1.0f})
            EXPECT_NEAR(lambdaSheen(x, alpha, half),
                        std::exp(2.0f * half - lambdaSheenNumericHelper(1.0f - x, alpha)),
                        1e-5f * lambdaSheen(x, alpha, half));
        EXPECT_NEAR(lambdaSheen(0.4999f, alpha, half), lambdaSheen(0.5001f, alpha, half),
                    1e-3f * lambdaSheen(0.5f, alpha, half));
    }
}

TEST(SheenTest, LobeIsColorTimesCharlieTimesVisibility) {
    const vec3 color(0.9f, 0.5f, 0.2f);
    for (float roughness : {0.1f, 0.4f, 1.0f})
        for (float cv : {1.0f, 0.6f, 0.15f})
            for (float cl : {0.9f, 0.4f, 0.1f})
                for (float phi : {0.0f, 1.5f, 3.0f}) {
                    const vec3 v = direction(cv, 0.0f), l = direction(cl, phi);
                    const BrdfPoint p = prepareBrdfPoint(base(), N, v);
                    const SheenPoint s = sheenAt(color, roughness, p);
                    const vec3 h = normalize(v + l);
                    const float alpha = roughness * roughness;
                    const float half = lambdaSheenNumericHelper(0.5f, alpha);
                    const double visibility = std::min(
                        1.0, 1.0 / ((1.0 + lambdaSheen(cv, alpha, half) + lambdaSheen(cl, alpha, half)) *
                                    4.0 * cv * cl));
                    const double expected = D_Charlie(dot(N, h), alpha) * visibility * cl;
                    const vec3 lobe = sheenTimesCosineAt(s, p, l);
                    for (int c = 0; c < 3; ++c)
                        EXPECT_NEAR(lobe[c], color[c] * expected, 2e-5 * std::max(1.0, expected))
                            << "roughness " << roughness << " N.V " << cv << " N.L " << cl << " phi " << phi;
                }
}

TEST(SheenTest, AlbedoQuadratureHasConverged) {
    for (float roughness : {MIN_SHEEN_ROUGHNESS, 0.3f, 0.7f, 1.0f})
        for (float cv : {0.02f, 0.3f, 0.7f, 1.0f})
            EXPECT_NEAR(std::min(integrateSheenAlbedo(cv, roughness, SHEEN_ALBEDO_SAMPLES), 1.0f),
                        std::min(integrateSheenAlbedo(cv, roughness, 16 * SHEEN_ALBEDO_SAMPLES), 1.0f), 1e-3)
                << "roughness " << roughness << " N.V " << cv;
}

// E at points between the table's texels, read as the GPU reads it, against a Monte Carlo integral of
// the shaded lobe (sheenTimesCosineAt, white). The tolerance is the bilinear interpolation's error over
// a 1/32 cell (E is smooth; largest where N.V -> 0 at low roughness, the lobe's excess region).
TEST(SheenTest, AlbedoTableMatchesMonteCarlo) {
    double largest = 0.0;
    for (float roughness : {0.09f, 0.23f, 0.51f, 0.86f})
        for (float cv : {0.04f, 0.27f, 0.55f, 0.93f}) {
            const vec3 v = direction(cv, 0.0f);
            const BrdfPoint p = prepareBrdfPoint(base(), N, v);
            const SheenPoint s = prepareSheenPoint(vec3(1.0f), roughness, p, 0.0f);
            const double reference = hemisphereIntegral(
                [&](vec3 l) { return static_cast<double>(sheenTimesCosineAt(s, p, l).x); }, 1u << 16);
            const double table = sheenAlbedo(cv, roughness);
            // In the excess region E climbs steeply towards N.V = 0 (SheenAlbedo.h): 0.05 there.
            const bool excess = roughness <= 0.15f && cv <= 0.06f;
            EXPECT_NEAR(table, std::min(reference, 1.0), excess ? 0.05 : 0.01)
                << "roughness " << roughness << " N.V " << cv;
            if (!excess) largest = std::max(largest, std::abs(table - reference));
            EXPECT_GT(reference, 0.0);
            // The table's one excess region (SheenAlbedo.h): grazing views at low roughness.
            if (roughness > 0.15f || cv > 0.06f) {
                EXPECT_LT(reference, 1.0) << roughness << " " << cv;
            }
        }
    RecordProperty("largest_albedo_error", std::to_string(largest));
}

TEST(SheenTest, NoSheenIsExactlyTheBase) {
    for (float cv : {1.0f, 0.6f, 0.1f})
        for (float cl : {1.0f, 0.5f, 0.05f}) {
            const vec3 v = direction(cv, 0.0f), l = direction(cl, 2.0f);
            const BrdfPoint p = prepareBrdfPoint(base(), N, v);
            const SheenPoint s = sheenAt(vec3(0.0f), 0.4f, p);
            EXPECT_EQ(s.baseWeight, 1.0f);
            EXPECT_EQ(sheenTimesCosineAt(s, p, l), vec3(0.0f));
            EXPECT_EQ(sheenedBrdfTimesCosineAt(p, s, l, sheenAlbedo(cl, s.roughness)),
                      brdfTimesCosineAt(p, l));
            EXPECT_EQ(sheenEnvironmentTimesBrdf(s, vec3(5.0f)), vec3(0.0f));
        }
}

// The sheened albedo towards v over a white Lambertian base: the base keeps at most 1 - E(N.V) (color
// 1), the sheen adds E_sheen(v) = E(N.V) up to the table's error, so the sum is at most 1 + that error
// (0.01 stated above). The lights' min(...) only lowers the base's share. Outside the lobe's own excess
// region (SheenAlbedo.h: N.V below 0.06 at roughness 0.15 or less), which the views here avoid.
TEST(SheenTest, WhiteFurnace) {
    double largest = 0.0;
    for (float roughness : {MIN_SHEEN_ROUGHNESS, 0.3f, 0.6f, 1.0f})
        for (float cv : {1.0f, 0.7f, 0.3f, 0.05f}) {
            const vec3 v = direction(cv, 0.0f);
            const BrdfPoint p = prepareBrdfPoint(whiteLambert(), N, v);
            const SheenPoint s = sheenAt(vec3(1.0f), roughness, p);
            const double albedo = hemisphereIntegral(
                [&](vec3 l) {
                    return static_cast<double>(
                        sheenedBrdfTimesCosineAt(p, s, l, sheenAlbedo(std::max(l.z, 0.0f), s.roughness)).x);
                },
                1u << 16);
            largest = std::max(largest, albedo);
            EXPECT_LE(albedo, 1.01) << "roughness " << roughness << " N.V " << cv;
            EXPECT_GT(albedo, 0.5) << "roughness " << roughness << " N.V " << cv;
        }
    RecordProperty("largest_albedo", std::to_string(largest));
}

TEST(SheenTest, StiffCasesAreFiniteAndNonNegative) {
    for (float roughness : {0.0f, MIN_SHEEN_ROUGHNESS, 1.0f})
        for (float cv : {1.0f, 1e-4f, 0.0f, -0.2f})
            for (float cl : {1.0f, 1e-6f, 0.0f, -0.5f}) {
                const vec3 v = normalize(vec3(std::sqrt(std::max(0.0f, 1.0f - cv * cv)), 0.0f, cv));
                const vec3 l = direction(std::clamp(cl, -1.0f, 1.0f), 3.1f);
                const BrdfPoint p = prepareBrdfPoint(base(), N, v);
                const SheenPoint s = sheenAt(vec3(1.0f), roughness, p);
                const vec3 f =
                    sheenedBrdfTimesCosineAt(p, s, l, sheenAlbedo(std::max(cl, 0.0f), s.roughness));
                for (int c = 0; c < 3; ++c) {
                    EXPECT_TRUE(std::isfinite(f[c])) << roughness << " " << cv << " " << cl;
                    EXPECT_GE(f[c], 0.0f) << roughness << " " << cv << " " << cl;
                }
                EXPECT_TRUE(std::isfinite(s.baseWeight));
                EXPECT_GE(s.baseWeight, 0.0f);
            }
}

} // namespace
} // namespace nacre::shading
