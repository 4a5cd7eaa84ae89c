#include "shading/ShIrradiance.h"

#include "math/SphericalHarmonics.h"

#include <cmath>
#include <stdexcept>

namespace nacre::shading {
namespace {
constexpr double PI_D = 3.14159265358979323846;
}

double clampedCosineCoefficient(int l) {
    if (l == 0) return PI_D;
    if (l == 1) return 2.0 * PI_D / 3.0;
    if (l % 2 == 1) return 0.0;
    // l! / (2^l ((l/2)!)^2), computed as a product to stay exact in double for l <= 8.
    double ratio = 1.0;
    for (int k = 1; k <= l; ++k) ratio *= k;
    double half = 1.0;
    for (int k = 1; k <= l / 2; ++k) half *= k;
    ratio /= std::pow(2.0, l) * half * half;
    const double sign = (l / 2 - 1) % 2 == 0 ? 1.0 : -1.0;
    return 2.0 * PI_D * sign / ((l + 2.0) * (l - 1.0)) * ratio;
}

const char* shWindowName(ShWindowType type) {
    switch (type) {
    case ShWindowType::None:
        return "none";
    case ShWindowType::Hann:
        return "hann";
    case ShWindowType::Lanczos:
        return "lanczos";
    }
    return "?";
}

ShWindowType parseShWindow(const std::string& name) {
    if (name == "none") return ShWindowType::None;
    if (name == "hann") return ShWindowType::Hann;
    if (name == "lanczos") return ShWindowType::Lanczos;
    throw std::invalid_argument("unknown SH window '" + name + "' (expected none, hann or lanczos)");
}

double shWindowWeight(const ShWindow& window, int l, int order) {
    const double t = static_cast<double>(l) / window.effectiveWidth(order);
    if (window.type == ShWindowType::None || l == 0) return 1.0;
    if (t >= 1.0) return 0.0;
    if (window.type == ShWindowType::Hann) return 0.5 * (1.0 + std::cos(PI_D * t));
    return std::sin(PI_D * t) / (PI_D * t);
}

glm::vec3 shIrradiance(const std::vector<glm::vec3>& radiance, int order, const ShWindow& window,
                       const glm::vec3& n) {
    const auto y = math::evaluateSh(n, order);
    glm::dvec3 sum(0.0);
    for (int l = 0; l <= order; ++l) {
        const double a = clampedCosineCoefficient(l) * shWindowWeight(window, l, order);
        for (int m = -l; m <= l; ++m)
            sum += a * static_cast<double>(y[static_cast<std::size_t>(math::shIndex(l, m))]) *
                   glm::dvec3(radiance[static_cast<std::size_t>(math::shIndex(l, m))]);
    }
    return glm::vec3(sum);
}

std::vector<glm::vec3> shaderIrradianceCoefficients(const std::vector<glm::vec3>& radiance, int order,
                                                    const ShWindow& window) {
    std::vector<glm::vec3> out(static_cast<std::size_t>(math::shCoefficientCount(order)));
    for (int l = 0; l <= order; ++l) {
        const double a = clampedCosineCoefficient(l) * shWindowWeight(window, l, order) / PI_D;
        for (int m = -l; m <= l; ++m) {
            const double k = math::shNormalization(l, m) * (m == 0 ? 1.0 : std::sqrt(2.0));
            const auto i = static_cast<std::size_t>(math::shIndex(l, m));
            out[i] = glm::vec3(a * k * glm::dvec3(radiance[i]));
        }
    }
    return out;
}

glm::vec3 shIrradianceOverPi(const std::vector<glm::vec3>& c, int order, const glm::vec3& n) {
    // Same recurrence as sh.glsl (and math::evaluateSh), with the normalization folded into c.
    float cosM = 1.0f, sinM = 0.0f, pmm = 1.0f;
    glm::vec3 sum(0.0f);
    for (int m = 0; m <= order; ++m) {
        if (m > 0) {
            float nextCos = cosM * n.x - sinM * n.y;
            sinM = cosM * n.y + sinM * n.x;
            cosM = nextCos;
            pmm *= 2.0f * float(m) - 1.0f;
        }
        float previous = 0.0f, current = pmm;
        for (int l = m; l <= order; ++l) {
            if (l == m + 1) {
                previous = current;
                current = n.z * (2.0f * float(m) + 1.0f) * pmm;
            } else if (l > m + 1) {
                float next =
                    ((2.0f * float(l) - 1.0f) * n.z * current - (float(l) + float(m) - 1.0f) * previous) /
                    float(l - m);
                previous = current;
                current = next;
            }
            int base = l * l + l;
            if (m == 0) {
                sum += c[static_cast<std::size_t>(base)] * current;
            } else {
                sum += c[static_cast<std::size_t>(base + m)] * (current * cosM);
                sum += c[static_cast<std::size_t>(base - m)] * (current * sinM);
            }
        }
    }
    return sum;
}

} // namespace nacre::shading
