// KHR_materials_anisotropy's CPU twin (shading/Anisotropy.h), held to the extension's definitions:
//  - at strength 0 the stretched lobe is exactly the isotropic BRDF (brdfTimesCosineAt), up to rounding;
//  - the anisotropic D is a normalized distribution of normals: the integral of D (N.H) over the
//    hemisphere is 1 at every strength and roughness;
//  - D is Burley's ellipse (T.H / alpha_t)^2 + (B.H / alpha_b)^2 + N.H^2 written out another way, and the
//    lobe stretches along t: a light reflected across t sees a wider highlight than one across b;
//  - white furnace: a white metal's directional albedo stays at most 1 (single scattering, as the
//    isotropic lobe's: WhiteFurnaceTest);
//  - the bent normal is n at strength 0 and unit and in the plane of n and the view's part along t
//    otherwise;
//  - finite and non-negative on the stiff cases (grazing view and light, roughness 0, strength 1).
#include "shading/Anisotropy.h"

#include "HemisphereSampling.h"
#include "shading/Constants.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>

namespace nacre::shading {
namespace {

const vec3 N(0.0f, 0.0f, 1.0f);
const vec3 T(1.0f, 0.0f, 0.0f);

using test::direction;
using test::radicalInverse2;

MaterialInputs material(float roughness, float metallic) {
    MaterialInputs m;
    m.baseColor = metallic > 0.5f ? vec3(1.0f) : vec3(0.6f, 0.4f, 0.2f);
    m.metallic = metallic;
    m.perceptualRoughness = roughness;
    return m;
}

TEST(AnisotropyTest, StrengthZeroIsTheIsotropicBrdf) {
    for (float roughness : {0.1f, 0.4f, 1.0f})
        for (float metallic : {0.0f, 1.0f})
            for (float cv : {1.0f, 0.5f, 0.1f})
                for (float cl : {0.9f, 0.4f, 0.05f})
                    for (float phi : {0.0f, 1.0f, 2.5f}) {
                        const vec3 v = direction(cv, 0.4f), l = direction(cl, phi);
                        const BrdfPoint p = prepareBrdfPoint(material(roughness, metallic), N, v);
                        const AnisotropyPoint a = prepareAnisotropyPoint(T, 0.0f, roughness, p);
                        const vec3 expected = brdfTimesCosineAt(p, l),
                                   got = anisotropicBrdfTimesCosineAt(p, a, l);
                        for (int c = 0; c < 3; ++c)
                            EXPECT_NEAR(got[c], expected[c], 2e-5f * std::max(1.0f, expected[c]))
                                << roughness << " " << metallic << " " << cv << " " << cl << " " << phi;
                    }
}

TEST(AnisotropyTest, DistributionIsNormalizedAndAnEllipse) {
    for (float roughness : {0.2f, 0.5f, 1.0f})
        for (float strength : {0.0f, 0.5f, 1.0f}) {
            const float alpha = roughness * roughness;
            const float alphaT = alpha + (1.0f - alpha) * strength * strength, alphaB = alpha;
            // Burley's form: 1 / (pi at ab ((T.H/at)^2 + (B.H/ab)^2 + N.H^2)^2).
            for (float ch : {1.0f, 0.8f, 0.3f})
                for (float phi : {0.0f, 0.7f, 1.6f}) {
                    const vec3 h = direction(ch, phi);
                    const double e = std::pow(h.x / alphaT, 2.0) + std::pow(h.y / alphaB, 2.0) + h.z * h.z;
                    const double expected = 1.0 / (PI * alphaT * alphaB * e * e);
                    EXPECT_NEAR(D_GGX_anisotropic(h.z, h.x, h.y, alphaT, alphaB), expected, 1e-4 * expected);
                }
            // The integral of D (N.H) over half vectors, by a midpoint grid in (s, phi) with
            // cos theta = 1 - s^2 (d cos theta = 2 s ds: points gather at the pole, where the sharpest
            // lobe here, alpha 0.04, lies).
            const int steps = 1024;
            double sum = 0.0;
            for (int i = 0; i < steps; ++i)
                for (int j = 0; j < steps; ++j) {
                    const double u = (i + 0.5) / steps;
                    const float ch = static_cast<float>(1.0 - u * u);
                    const vec3 h = direction(ch, 2.0f * PI * (static_cast<float>(j) + 0.5f) / steps);
                    sum += D_GGX_anisotropic(h.z, h.x, h.y, alphaT, alphaB) * h.z * 2.0 * u;
                }
            EXPECT_NEAR(sum * 2.0 * PI / (double(steps) * steps), 1.0, 2e-3)
                << "roughness " << roughness << " strength " << strength;
        }
}

TEST(AnisotropyTest, HighlightStretchesAlongTheDirection) {
    // A shiny metal seen head on: the lobe's value a fixed angle away from the mirror direction is
    // larger when that angle is taken along t than along b.
    const vec3 v = N;
    const BrdfPoint p = prepareBrdfPoint(material(0.3f, 1.0f), N, v);
    const AnisotropyPoint a = prepareAnisotropyPoint(T, 0.8f, 0.3f, p);
    const float tilt = 0.3f;
    const vec3 alongT = normalize(vec3(std::sin(tilt), 0.0f, std::cos(tilt)));
    const vec3 alongB = normalize(vec3(0.0f, std::sin(tilt), std::cos(tilt)));
    EXPECT_GT(anisotropicBrdfTimesCosineAt(p, a, alongT).x,
              5.0f * anisotropicBrdfTimesCosineAt(p, a, alongB).x);
}

// The directional albedo of a white metal (F = 1 at every angle only for F0 = 1), by uniform directions.
TEST(AnisotropyTest, WhiteFurnace) {
    for (float roughness : {0.3f, 0.6f, 1.0f})
        for (float strength : {0.0f, 0.5f, 1.0f})
            for (float cv : {1.0f, 0.5f, 0.15f}) {
                const vec3 v = direction(cv, 0.3f);
                const BrdfPoint p = prepareBrdfPoint(material(roughness, 1.0f), N, v);
                const AnisotropyPoint a = prepareAnisotropyPoint(T, strength, roughness, p);
                const std::uint32_t count = 1u << 18;
                double sum = 0.0;
                for (std::uint32_t i = 0; i < count; ++i) {
                    const float cl = (static_cast<float>(i) + 0.5f) / static_cast<float>(count);
                    sum += anisotropicBrdfTimesCosineAt(
                               p, a, direction(cl, static_cast<float>(2.0 * PI * radicalInverse2(i))))
                               .x;
                }
                const double albedo = sum * 2.0 * PI / count;
                EXPECT_LE(albedo, 1.005) << roughness << " " << strength << " " << cv;
                EXPECT_GT(albedo, 0.3) << roughness << " " << strength << " " << cv;
            }
}

TEST(AnisotropyTest, BentNormal) {
    const vec3 v = direction(0.6f, 0.9f);
    const BrdfPoint p = prepareBrdfPoint(material(0.4f, 1.0f), N, v);
    const vec3 none = anisotropicBentNormal(prepareAnisotropyPoint(T, 0.0f, 0.4f, p), p, 0.4f);
    EXPECT_NEAR(glm::length(none - N), 0.0f, 1e-6f);
    const AnisotropyPoint a = prepareAnisotropyPoint(T, 1.0f, 0.4f, p);
    const vec3 bent = anisotropicBentNormal(a, p, 0.4f);
    EXPECT_NEAR(glm::length(bent), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(bent, a.b), 0.0f, 1e-5f); // in the plane of n and t
    EXPECT_GT(glm::dot(bent, N), 0.0f);
    EXPECT_GT(glm::length(bent - N), 0.05f);
}

TEST(AnisotropyTest, StiffCasesAreFiniteAndNonNegative) {
    for (float roughness : {0.0f, 0.045f, 1.0f})
        for (float strength : {0.0f, 1.0f})
            for (float cv : {1.0f, 1e-4f, 0.0f, -0.2f})
                for (float cl : {1.0f, 1e-6f, 0.0f, -0.5f}) {
                    const vec3 v = normalize(vec3(std::sqrt(std::max(0.0f, 1.0f - cv * cv)), 0.0f, cv));
                    const vec3 l = direction(std::clamp(cl, -1.0f, 1.0f), 3.1f);
                    const BrdfPoint p = prepareBrdfPoint(material(roughness, 1.0f), N, v);
                    const AnisotropyPoint a = prepareAnisotropyPoint(T, strength, roughness, p);
                    const vec3 f = anisotropicBrdfTimesCosineAt(p, a, l);
                    const vec3 bent = anisotropicBentNormal(a, p, roughness);
                    for (int c = 0; c < 3; ++c) {
                        EXPECT_TRUE(std::isfinite(f[c]))
                            << roughness << " " << strength << " " << cv << " " << cl;
                        EXPECT_GE(f[c], 0.0f);
                        EXPECT_TRUE(std::isfinite(bent[c]));
                    }
                }
    // v along -l (opposite): no half vector, 0.
    const BrdfPoint p = prepareBrdfPoint(material(0.5f, 1.0f), N, direction(0.5f, 0.0f));
    const AnisotropyPoint a = prepareAnisotropyPoint(T, 1.0f, 0.5f, p);
    EXPECT_EQ(anisotropicBrdfTimesCosineAt(p, a, -direction(0.5f, 0.0f)), vec3(0.0f));
}

} // namespace
} // namespace nacre::shading
