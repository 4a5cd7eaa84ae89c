#include "math/SphericalHarmonics.h"

#include <cmath>

namespace nacre::math {

double shNormalization(int l, int m) {
    const int am = m < 0 ? -m : m;
    double ratio = 1.0; // (l - |m|)! / (l + |m|)!
    for (int k = l - am + 1; k <= l + am; ++k) ratio /= k;
    constexpr double FOUR_PI = 12.566370614359172;
    return std::sqrt((2.0 * l + 1.0) / FOUR_PI * ratio);
}

void evaluateSh(const glm::vec3& direction, int order, float* out) {
    const double x = direction.x, y = direction.y, z = direction.z;
    // cosM + i sinM = (x + i y)^m: sin^m(theta) e^(i m phi), the factor the Legendre functions lack.
    double cosM = 1.0, sinM = 0.0;
    double pmm = 1.0; // P~_m^m = (2m - 1)!!, the associated Legendre function without sin^m(theta)
    for (int m = 0; m <= order; ++m) {
        if (m > 0) {
            const double nextCos = cosM * x - sinM * y;
            sinM = cosM * y + sinM * x;
            cosM = nextCos;
            pmm *= 2.0 * m - 1.0;
        }
        double previous = 0.0, current = pmm; // P~_{l-1}^m, P~_l^m starting at l = m
        for (int l = m; l <= order; ++l) {
            if (l == m + 1) {
                previous = current;
                current = z * (2.0 * m + 1.0) * pmm;
            } else if (l > m + 1) {
                const double next = ((2.0 * l - 1.0) * z * current - (l + m - 1.0) * previous) / (l - m);
                previous = current;
                current = next;
            }
            const double k = shNormalization(l, m);
            if (m == 0) {
                out[shIndex(l, 0)] = static_cast<float>(k * current);
            } else {
                constexpr double SQRT2 = 1.4142135623730951;
                out[shIndex(l, m)] = static_cast<float>(SQRT2 * k * current * cosM);
                out[shIndex(l, -m)] = static_cast<float>(SQRT2 * k * current * sinM);
            }
        }
    }
}

std::vector<float> evaluateSh(const glm::vec3& direction, int order) {
    std::vector<float> values(static_cast<std::size_t>(shCoefficientCount(order)));
    evaluateSh(direction, order, values.data());
    return values;
}

} // namespace nacre::math
