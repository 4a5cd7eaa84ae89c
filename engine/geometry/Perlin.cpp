#include "geometry/Perlin.h"

#include <algorithm>
#include <cmath>

namespace nacre::geometry {
namespace {

// splitmix64 (Steele, Lea, Flood 2014): a well-mixed 64-bit sequence from any seed, seed 0 included.
std::uint64_t splitmix64(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

double fade(double t) {
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}
double lerp(double t, double a, double b) {
    return a + t * (b - a);
}
// The reference grad(): the low 4 bits of the hash pick one of 12 edge directions (4 repeated).
double grad(int hash, double x, double y, double z) {
    const int h = hash & 15;
    const double u = h < 8 ? x : y;
    const double v = h < 4 ? y : (h == 12 || h == 14) ? x : z;
    return ((h & 1) == 0 ? u : -u) + ((h & 2) == 0 ? v : -v);
}

std::int64_t wrapCell(std::int64_t cell, std::int64_t period) {
    if (period <= 0) return cell;
    const std::int64_t m = cell % period;
    return m < 0 ? m + period : m;
}

} // namespace

PerlinNoise::PerlinNoise(std::uint32_t seed) {
    std::array<std::uint8_t, 256> p{};
    for (int i = 0; i < 256; ++i) p[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(i);
    std::uint64_t state = seed;
    for (std::size_t i = 255; i > 0; --i) {
        const std::size_t j = static_cast<std::size_t>(splitmix64(state) % (i + 1));
        std::swap(p[i], p[j]);
    }
    for (std::size_t i = 0; i < 512; ++i) permutation_[i] = p[i & 255];
}

double PerlinNoise::noise(double x, double y, double z) const {
    const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
    // The cell modulo 256, computed in 64 bits so that huge coordinates do not overflow an int.
    const int X = static_cast<int>(static_cast<std::int64_t>(fx) & 255);
    const int Y = static_cast<int>(static_cast<std::int64_t>(fy) & 255);
    const int Z = static_cast<int>(static_cast<std::int64_t>(fz) & 255);
    x -= fx;
    y -= fy;
    z -= fz;
    const double u = fade(x), v = fade(y), w = fade(z);
    const auto& p = permutation_;
    const int A = p[X] + Y, AA = p[A] + Z, AB = p[A + 1] + Z;
    const int B = p[X + 1] + Y, BA = p[B] + Z, BB = p[B + 1] + Z;
    return lerp(w,
                lerp(v, lerp(u, grad(p[AA], x, y, z), grad(p[BA], x - 1, y, z)),
                     lerp(u, grad(p[AB], x, y - 1, z), grad(p[BB], x - 1, y - 1, z))),
                lerp(v, lerp(u, grad(p[AA + 1], x, y, z - 1), grad(p[BA + 1], x - 1, y, z - 1)),
                     lerp(u, grad(p[AB + 1], x, y - 1, z - 1), grad(p[BB + 1], x - 1, y - 1, z - 1))));
}

double PerlinNoise::noise2(double x, double y, std::int64_t periodX, std::int64_t periodY) const {
    const double fx = std::floor(x), fy = std::floor(y);
    const std::int64_t cellX = static_cast<std::int64_t>(fx), cellY = static_cast<std::int64_t>(fy);
    // Corner hashes as the reference's p[p[p[X]+Y]+Z] with Z = 0, the cells wrapped first: the doubled
    // table makes p[p[X]+Y+1] equal p[p[X]+((Y+1)&255)], so wrapping changes nothing without a period.
    const int X0 = static_cast<int>(wrapCell(cellX, periodX) & 255);
    const int X1 = static_cast<int>(wrapCell(cellX + 1, periodX) & 255);
    const int Y0 = static_cast<int>(wrapCell(cellY, periodY) & 255);
    const int Y1 = static_cast<int>(wrapCell(cellY + 1, periodY) & 255);
    const auto& p = permutation_;
    const auto hash = [&](int cx, int cy) { return p[p[p[cx] + cy]]; };
    x -= fx;
    y -= fy;
    const double u = fade(x), v = fade(y);
    return lerp(v, lerp(u, grad(hash(X0, Y0), x, y, 0.0), grad(hash(X1, Y0), x - 1, y, 0.0)),
                lerp(u, grad(hash(X0, Y1), x, y - 1, 0.0), grad(hash(X1, Y1), x - 1, y - 1, 0.0)));
}

double PerlinNoise::fractal(glm::dvec2 uv, double frequency, int octaves) const {
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return 0.5;
    // A whole-number frequency tiles the unit square: octave i wraps every frequency * 2^i cells.
    const bool tiles = frequency == std::floor(frequency) && frequency * std::ldexp(1.0, octaves) < 4.0e18;
    double sum = 0.0, amplitudes = 0.0, amplitude = 1.0, f = frequency;
    for (int octave = 0; octave < octaves; ++octave) {
        const std::int64_t period = tiles ? static_cast<std::int64_t>(f) : 0;
        sum += amplitude * noise2(uv.x * f, uv.y * f, period, period);
        amplitudes += amplitude;
        amplitude *= 0.5;
        f *= 2.0;
    }
    return std::clamp(0.5 + 0.5 * sum / amplitudes, 0.0, 1.0);
}

double perlinValue(const scene::PerlinNoiseParams& params, glm::dvec2 uv) {
    return PerlinNoise(params.seed).fractal(uv, params.frequency, params.octaves);
}

} // namespace nacre::geometry
