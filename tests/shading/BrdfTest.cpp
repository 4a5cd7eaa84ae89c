#include "shading/Brdf.h"

#include "HemisphereSampling.h"
#include "shading/Constants.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <vector>

namespace nacre::shading {
namespace {

const vec3 N(0.0f, 0.0f, 1.0f);

using test::direction;

bool finiteAndNonNegative(const vec3& c) {
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(c[i]) || c[i] < 0.0f) return false;
    }
    return true;
}

std::vector<MaterialInputs> materials() {
    std::vector<MaterialInputs> result;
    for (float metallic : {0.0f, 0.5f, 1.0f}) {
        for (float roughness : {0.0f, 0.05f, 0.3f, 0.7f, 1.0f}) {
            for (float weight : {0.0f, 1.0f}) {
                MaterialInputs m;
                m.baseColor = vec3(0.9f, 0.5f, 0.1f);
                m.metallic = metallic;
                m.perceptualRoughness = roughness;
                m.dielectricF0 = dielectricF0FromIor(1.5f, vec3(1.0f));
                m.specularWeight = weight;
                result.push_back(m);
            }
        }
    }
    return result;
}

TEST(BrdfTest, DielectricF0FromIorFollowsTheExtensions) {
    EXPECT_NEAR(dielectricF0FromIor(1.5f, vec3(1.0f)).x, 0.04f, 1e-7f); // glTF's default
    EXPECT_NEAR(dielectricF0FromIor(1.0f, vec3(1.0f)).y, 0.0f, 1e-7f);  // no interface, no reflection
    EXPECT_EQ(dielectricF0FromIor(0.0f, vec3(1.0f)), vec3(1.0f));       // spec-gloss conversion
    const vec3 colored = dielectricF0FromIor(1.5f, vec3(2.0f, 0.5f, 100.0f));
    EXPECT_NEAR(colored.x, 0.08f, 1e-6f);
    EXPECT_NEAR(colored.y, 0.02f, 1e-6f);
    EXPECT_EQ(colored.z, 1.0f); // clamped to 1
}

TEST(BrdfTest, TermsHaveTheirKnownValues) {
    // F: f0 at normal incidence, f90 at grazing.
    EXPECT_NEAR(F_Schlick(vec3(0.04f), vec3(1.0f), 1.0f).x, 0.04f, 1e-7f);
    EXPECT_NEAR(F_Schlick(vec3(0.04f), vec3(0.5f), 0.0f).x, 0.5f, 1e-7f);
    // D at N.H = 1 is 1 / (pi alpha^2); at alpha = 1, D is uniform: 1 / pi.
    EXPECT_NEAR(D_GGX(1.0f, 0.5f), 1.0f / (PI * 0.25f), 1e-5f);
    EXPECT_NEAR(D_GGX(0.3f, 1.0f), 1.0f / PI, 1e-6f);
    // V at alpha = 1 is 0.5 / (N.L + N.V) (sqrt(...) = 1); at N.L = N.V = 1 it is 1/4 for any alpha.
    EXPECT_NEAR(V_SmithGGXCorrelated(0.3f, 0.6f, 1.0f), 0.5f / 0.9f, 1e-6f);
    EXPECT_NEAR(V_SmithGGXCorrelated(1.0f, 1.0f, 0.2f), 0.25f, 1e-6f);
    EXPECT_EQ(V_SmithGGXCorrelated(0.0f, 0.0f, 0.5f), 0.0f);
    EXPECT_NEAR(diffuseLambert(vec3(1.0f)).x, 1.0f / PI, 1e-7f);
    EXPECT_EQ(alphaFromPerceptualRoughness(0.5f), 0.25f);
    EXPECT_EQ(alphaFromPerceptualRoughness(0.0f), MIN_PERCEPTUAL_ROUGHNESS * MIN_PERCEPTUAL_ROUGHNESS);
}

TEST(BrdfTest, GgxIsNormalizedOverProjectedHalfVectors) {
    // int D(h) (n.h) dw_h = 1 (Walter et al. 2007 eq. 4), by midpoint quadrature in cos(theta_h).
    for (float alpha : {0.1f, 0.4f, 1.0f}) {
        constexpr int STEPS = 200000;
        double integral = 0.0;
        for (int i = 0; i < STEPS; ++i) {
            const double cosTheta = (i + 0.5) / STEPS;
            integral += D_GGX(static_cast<float>(cosTheta), alpha) * cosTheta * 2.0 * M_PI / STEPS;
        }
        EXPECT_NEAR(integral, 1.0, 1e-3) << "alpha = " << alpha;
    }
}

TEST(BrdfTest, IsNonNegativeAndFiniteEverywhere) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (const MaterialInputs& m : materials()) {
        for (int i = 0; i < 2000; ++i) {
            const vec3 v =
                direction(2.0f * unit(random) - 1.0f, 6.2831853f * unit(random)); // both hemispheres
            const vec3 l = direction(2.0f * unit(random) - 1.0f, 6.2831853f * unit(random));
            ASSERT_TRUE(finiteAndNonNegative(brdfTimesCosine(m, N, v, l)))
                << "metallic " << m.metallic << " roughness " << m.perceptualRoughness;
        }
    }
}

TEST(BrdfTest, IsReciprocal) {
    // Helmholtz reciprocity f(v, l) = f(l, v), i.e. brdfTimesCosine(v, l) / N.L = brdfTimesCosine(l, v) /
    // N.V.
    std::mt19937 random(11);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (const MaterialInputs& m : materials()) {
        for (int i = 0; i < 500; ++i) {
            const vec3 v = direction(0.01f + 0.99f * unit(random), 6.2831853f * unit(random));
            const vec3 l = direction(0.01f + 0.99f * unit(random), 6.2831853f * unit(random));
            const vec3 forward = brdfTimesCosine(m, N, v, l) / l.z;
            const vec3 backward = brdfTimesCosine(m, N, l, v) / v.z;
            for (int c = 0; c < 3; ++c) {
                ASSERT_NEAR(forward[c], backward[c], 1e-4f * std::max(1.0f, forward[c]))
                    << "metallic " << m.metallic << " roughness " << m.perceptualRoughness;
            }
        }
    }
}

TEST(BrdfTest, StiffCasesStayFiniteAndNonNegative) {
    const vec3 up = N;
    const vec3 grazingExact(1.0f, 0.0f, 0.0f);                   // N.V = 0 exactly
    const vec3 grazingTiny = normalize(vec3(1.0f, 0.0f, 1e-7f)); // N.V = 1e-7
    const vec3 belowHorizon = normalize(vec3(0.3f, 0.0f, -0.5f));
    for (const MaterialInputs& m : materials()) {
        for (const vec3& v : {up, grazingExact, grazingTiny, belowHorizon, -grazingTiny}) {
            for (const vec3& l : {up, grazingExact, grazingTiny, normalize(vec3(-1.0f, 0.0f, 1e-7f)),
                                  normalize(vec3(-1.0f, 0.0f, 0.01f))}) {
                ASSERT_TRUE(finiteAndNonNegative(brdfTimesCosine(m, N, v, l)));
            }
            EXPECT_EQ(brdfTimesCosine(m, N, v, belowHorizon), vec3(0.0f)); // light below the horizon
            EXPECT_EQ(brdfTimesCosine(m, N, v, -up), vec3(0.0f));
        }
    }
}

TEST(BrdfTest, RoughnessZeroHasAFinitePeak) {
    MaterialInputs mirror;
    mirror.baseColor = vec3(1.0f);
    mirror.metallic = 1.0f;
    mirror.perceptualRoughness = 0.0f;
    const vec3 peak = brdfTimesCosine(mirror, N, N, N); // mirror direction, normal incidence
    // D = 1 / (pi r^4) at the clamped roughness, V = 1/4, F = 1.
    const float a = MIN_PERCEPTUAL_ROUGHNESS * MIN_PERCEPTUAL_ROUGHNESS;
    const float expected = 0.25f / (PI * a * a);
    EXPECT_TRUE(std::isfinite(peak.x));
    EXPECT_NEAR(peak.x, expected, 0.02f * expected); // the fp32 cancellation bound (constants.glsl)
    EXPECT_LT(peak.x, 65504.0f);                     // fits a half-float target
    // Off the mirror direction it falls off steeply.
    EXPECT_LT(brdfTimesCosine(mirror, N, N, direction(std::cos(0.05f), 0.0f)).x, 1e-3f * peak.x);
}

TEST(BrdfTest, SpecularWeightZeroLeavesLambert) {
    MaterialInputs m;
    m.baseColor = vec3(0.6f);
    m.metallic = 0.0f;
    m.perceptualRoughness = 0.4f;
    m.specularWeight = 0.0f;
    const vec3 l = direction(0.8f, 0.3f);
    const vec3 result = brdfTimesCosine(m, N, direction(0.5f, 2.0f), l);
    EXPECT_NEAR(result.x, 0.6f / PI * l.z, 1e-6f);
}

} // namespace
} // namespace nacre::shading
