// KHR_materials_iridescence's CPU twin (shading/Iridescence.h), held to the physics it approximates:
//  - the spectral integral is normalized: at zero optical path difference and phase the sensitivity is
//    the XYZ white (1, 1, 1) (the fit integrates the CIE curves to 1);
//  - a film with the index of air is no film at normal incidence: its reflectance is the base's F0 (up
//    to the order-1 and 2 terms that the clamped R123 >= 1e-5 leaves, below 0.01);
//  - a thick film loses its interference (the Gaussian fit's envelope exp(-phase^2 variance) vanishes):
//    the reflectance is the incoherent Airy sum R12 + T121^2 R23 / (1 - R12 R23), computed here;
//  - a film's color changes with its thickness and the view (the iridescence itself), and its
//    reflectance stays non-negative (the fit's out-of-gamut excess clamped at 0) and below the measured
//    bounds stated below;
//  - no film (factor 0 or thickness 0) leaves the BrdfPoint exactly as it is; factor 1 makes the
//    Fresnel ends both the film's (a reflectance that no longer depends on V.H);
//  - finite on the stiff cases (grazing view, a mirror base F0 = 1, the thinnest and thickest films).
#include "shading/Iridescence.h"

#include "HemisphereSampling.h"
#include "shading/Constants.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace nacre::shading {
namespace {

const vec3 N(0.0f, 0.0f, 1.0f);
// CIE XYZ to linear sRGB (IEC 61966-2-1), inverted below to read the sensitivity back as XYZ.
const mat3 XYZ_TO_SRGB(3.2404542f, -0.9692660f, 0.0556434f, -1.5371385f, 1.8760108f, -0.2040259f, -0.4985314f,
                       0.0415560f, 1.0572252f);

float schlick(float f0, float cosine) {
    return f0 + (1.0f - f0) * std::pow(1.0f - cosine, 5.0f);
}

TEST(IridescenceTest, SensitivityIsNormalized) {
    const vec3 xyz = glm::inverse(XYZ_TO_SRGB) * iridescenceSensitivity(0.0f, vec3(0.0f));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(xyz[c], 1.0f, 2e-3f) << c;
}

// At normal incidence only: off it, Schlick's approximation at the index-matched air-film interface
// still reflects (1 - cos)^5, which then interferes with the base's reflection (the model's own limit,
// the extension's as well).
TEST(IridescenceTest, AirFilmIsTheBase) {
    for (float f0 : {0.04f, 0.5f, 0.9f})
        for (float cosine : {1.0f}) {
            const vec3 film = iridescenceFresnel(1.0f, cosine, 300.0f, vec3(f0));
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(film[c], schlick(f0, cosine), 0.01f) << f0 << " " << cosine;
        }
}

TEST(IridescenceTest, ThickFilmIsTheIncoherentSum) {
    const float ior = 1.5f, f0 = 0.3f, thickness = 20000.0f; // 20 um: thousands of waves
    for (float cosine : {1.0f, 0.7f, 0.3f}) {
        const float r0 = (ior - 1.0f) / (ior + 1.0f);
        const float R12 = schlick(r0 * r0, cosine);
        const float cos2 = std::sqrt(1.0f - (1.0f - cosine * cosine) / (ior * ior));
        const float baseIor = (1.0f + std::sqrt(f0)) / (1.0f - std::sqrt(f0));
        const float r1 = (baseIor - ior) / (baseIor + ior);
        const float R23 = schlick(r1 * r1, cos2);
        const float T121 = 1.0f - R12;
        const float incoherent = R12 + T121 * T121 * R23 / (1.0f - R12 * R23);
        const vec3 film = iridescenceFresnel(ior, cosine, thickness, vec3(f0));
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(film[c], incoherent, 1e-4f) << cosine << " " << c;
    }
}

TEST(IridescenceTest, ColorChangesWithThicknessAndViewAndStaysAReflectance) {
    // Over a dielectric base the film reflects at most 0.894 (measured); over a mirror-like metal
    // (F0 0.9) the sRGB of its spectral reflectance leaves the gamut towards grazing views: 1.229 in one
    // channel at ior 1.8, 245 nm, N.V 0.1, kept as the extension defines it (docs/shading.md).
    for (float f0 : {0.04f, 0.9f}) {
        float largest = 0.0f;
        for (float ior : {1.3f, 1.8f})
            for (float thickness = 0.0f; thickness <= 1200.0f; thickness += 5.0f)
                for (float cosine : {1.0f, 0.7f, 0.4f, 0.1f}) {
                    const vec3 film = iridescenceFresnel(ior, cosine, thickness, vec3(f0));
                    for (int c = 0; c < 3; ++c) {
                        EXPECT_GE(film[c], 0.0f);
                        largest = std::max(largest, film[c]);
                    }
                }
        EXPECT_LE(largest, f0 < 0.5f ? 0.9f : 1.23f) << "base F0 " << f0;
    }
    // A soap-like film (ior 1.3) on glass seen head on: 250 and 400 nm give different colors, and
    // the color at 400 nm changes towards grazing view.
    const vec3 a = iridescenceFresnel(1.3f, 1.0f, 250.0f, vec3(0.04f)),
               b = iridescenceFresnel(1.3f, 1.0f, 400.0f, vec3(0.04f));
    const vec3 c = iridescenceFresnel(1.3f, 0.5f, 400.0f, vec3(0.04f));
    EXPECT_GT(glm::length(a / (a.x + a.y + a.z) - b / (b.x + b.y + b.z)), 0.05f);
    EXPECT_GT(glm::length(c / (c.x + c.y + c.z) - b / (b.x + b.y + b.z)), 0.05f);
}

MaterialInputs material(float metallic) {
    MaterialInputs m;
    m.baseColor = vec3(0.9f, 0.6f, 0.3f);
    m.metallic = metallic;
    m.perceptualRoughness = 0.4f;
    return m;
}

TEST(IridescenceTest, NoFilmLeavesThePointAndAFullFilmReplacesItsFresnel) {
    for (float metallic : {0.0f, 1.0f}) {
        const MaterialInputs m = material(metallic);
        const BrdfPoint p = prepareBrdfPoint(m, N, test::direction(0.7f, 0.0f));
        for (const auto& [factor, thickness] : {std::pair{0.0f, 300.0f}, std::pair{1.0f, 0.0f}}) {
            const BrdfPoint q = iridescentBrdfPoint(p, m, factor, 1.3f, thickness);
            EXPECT_EQ(q.specularF0, p.specularF0);
            EXPECT_EQ(q.specularF90, p.specularF90);
            EXPECT_EQ(q.dielectricF0, p.dielectricF0);
            EXPECT_EQ(q.dielectricF90, p.dielectricF90);
        }
        const BrdfPoint full = iridescentBrdfPoint(p, m, 1.0f, 1.3f, 300.0f);
        const vec3 film =
            iridescenceFresnel(1.3f, p.NdotV, 300.0f, metallic > 0.5f ? m.baseColor : m.dielectricF0);
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(full.specularF0[c], film[c], 1e-6f);
            EXPECT_NEAR(full.specularF90[c], film[c], 1e-6f);
        }
    }
}

TEST(IridescenceTest, StiffCasesAreFinite) {
    for (float cosine : {1.0f, 1e-4f, 0.0f})
        for (float f0 : {0.0f, 0.04f, 1.0f})
            for (float thickness : {0.0f, 1e-3f, 100.0f, 1e5f})
                for (float ior : {1.0f, 1.3f, 3.0f}) {
                    const vec3 film = iridescenceFresnel(ior, cosine, thickness, vec3(f0));
                    for (int c = 0; c < 3; ++c) {
                        EXPECT_TRUE(std::isfinite(film[c]))
                            << cosine << " " << f0 << " " << thickness << " " << ior;
                        EXPECT_GE(film[c], 0.0f);
                    }
                }
}

} // namespace
} // namespace nacre::shading
