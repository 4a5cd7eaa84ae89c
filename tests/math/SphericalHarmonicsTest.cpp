// Guards the SH basis: the closed forms of bands 0-2, orthonormality (numerical integration over the
// sphere) up to order 8, and finiteness at the poles.
#include "math/SphericalHarmonics.h"

#include <cmath>
#include <gtest/gtest.h>

namespace nacre::math {
namespace {

TEST(SphericalHarmonicsTest, MatchesClosedFormsOfLowBands) {
    const glm::vec3 d = glm::normalize(glm::vec3(0.3f, -0.5f, 0.8f));
    const auto y = evaluateSh(d, 2);
    EXPECT_NEAR(y[0], 0.282095f, 1e-6f);
    EXPECT_NEAR(y[shIndex(1, -1)], 0.488603f * d.y, 1e-6f);
    EXPECT_NEAR(y[shIndex(1, 0)], 0.488603f * d.z, 1e-6f);
    EXPECT_NEAR(y[shIndex(1, 1)], 0.488603f * d.x, 1e-6f);
    EXPECT_NEAR(y[shIndex(2, -2)], 1.092548f * d.x * d.y, 1e-6f);
    EXPECT_NEAR(y[shIndex(2, -1)], 1.092548f * d.y * d.z, 1e-6f);
    EXPECT_NEAR(y[shIndex(2, 0)], 0.315392f * (3.0f * d.z * d.z - 1.0f), 1e-6f);
    EXPECT_NEAR(y[shIndex(2, 1)], 1.092548f * d.x * d.z, 1e-6f);
    EXPECT_NEAR(y[shIndex(2, 2)], 0.546274f * (d.x * d.x - d.y * d.y), 1e-6f);
}

// Gauss-Legendre nodes and weights on [-1, 1] (Newton iteration on P_n).
void gaussLegendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
    const double pi = 3.14159265358979323846;
    nodes.assign(static_cast<std::size_t>(n), 0.0);
    weights.assign(static_cast<std::size_t>(n), 0.0);
    for (int i = 0; i < n; ++i) {
        double x = std::cos(pi * (i + 0.75) / (n + 0.5)), derivative = 1.0;
        for (int iteration = 0; iteration < 100; ++iteration) {
            double p0 = 1.0, p1 = x;
            for (int k = 2; k <= n; ++k) {
                const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            derivative = n * (x * p1 - p0) / (x * x - 1.0);
            const double step = p1 / derivative;
            x -= step;
            if (std::abs(step) < 1e-15) break;
        }
        nodes[static_cast<std::size_t>(i)] = x;
        weights[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - x * x) * derivative * derivative);
    }
}

TEST(SphericalHarmonicsTest, IsOrthonormalUpToOrder8) {
    constexpr int order = MAX_SH_ORDER, n = shCoefficientCount(order);
    std::vector<double> gram(static_cast<std::size_t>(n * n), 0.0);
    // Gauss-Legendre in z (exact for the degree-16 polynomials products of two bands give) and a
    // uniform rule in phi (exact for trigonometric polynomials of degree < 64).
    std::vector<double> nodes, weights;
    gaussLegendre(24, nodes, weights);
    const int columns = 64;
    std::vector<float> y(static_cast<std::size_t>(n));
    const double pi = 3.14159265358979323846;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const double z = nodes[i];
        const double s = std::sqrt(1.0 - z * z);
        for (int j = 0; j < columns; ++j) {
            const double phi = (j + 0.5) * 2.0 * pi / columns;
            evaluateSh(glm::vec3(static_cast<float>(s * std::cos(phi)), static_cast<float>(s * std::sin(phi)),
                                 static_cast<float>(z)),
                       order, y.data());
            const double weight = weights[i] * 2.0 * pi / columns;
            for (int a = 0; a < n; ++a)
                for (int b = a; b < n; ++b) gram[static_cast<std::size_t>(a * n + b)] += y[a] * y[b] * weight;
        }
    }
    // Float evaluation of the basis: 1e-5 is a few ulps of the largest products.
    for (int a = 0; a < n; ++a)
        for (int b = a; b < n; ++b)
            EXPECT_NEAR(gram[static_cast<std::size_t>(a * n + b)], a == b ? 1.0 : 0.0, 1e-5) << a << "," << b;
}

TEST(SphericalHarmonicsTest, FiniteAtThePoles) {
    for (glm::vec3 d : {glm::vec3(0, 0, 1), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0)}) {
        for (float value : evaluateSh(d, MAX_SH_ORDER)) EXPECT_TRUE(std::isfinite(value));
    }
}

} // namespace
} // namespace nacre::math
