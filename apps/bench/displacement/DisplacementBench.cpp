// nacre-bench-displacement: error against run time of NACRE_materials_displacement.
//
//   build/bin/nacre-bench-displacement                      # levels 0..4, Loop and linear
//   build/bin/nacre-bench-displacement --benchmark_filter=Loop
//
// Input: the unit square in XZ (uv = (x, z)), 224 x 224 quads = 100 352 triangles. Height: the course's
// Perlin noise, h(u, v) = 0.05 * t(u, v), t the fractal sum at frequency 8 with 6 octaves (seed 1),
// evaluated exactly at every vertex (no texture, so the error below is the tessellation's alone).
// Per level n: wall time of geometry::displacePrimitive (subdivide, sample, displace, normals; no
// tangents), the peak heap growth during it (global operator new counted here), the output mesh's
// bytes, and the vertical distance |y - h(x, z)| between the displaced surface and the analytic height
// field, at every vertex and at the centroid and edge midpoints of every triangle (an upper bound
// on the Euclidean distance to the height field's surface). Max and mean over those samples.

#include "geometry/Displacement.h"
#include "geometry/Perlin.h"

#include <atomic>
#include <benchmark/benchmark.h>
#include <cstdlib>
#include <malloc.h>
#include <new>

namespace {

std::atomic<std::size_t> liveBytes{0};
std::atomic<std::size_t> peakBytes{0};

void* countedAllocate(std::size_t size) {
    void* pointer = std::malloc(size == 0 ? 1 : size);
    if (!pointer) throw std::bad_alloc();
    const std::size_t now = liveBytes += malloc_usable_size(pointer);
    std::size_t peak = peakBytes.load();
    while (now > peak && !peakBytes.compare_exchange_weak(peak, now)) {
    }
    return pointer;
}

void countedFree(void* pointer) noexcept {
    if (!pointer) return;
    liveBytes -= malloc_usable_size(pointer);
    std::free(pointer);
}

} // namespace

void* operator new(std::size_t size) {
    return countedAllocate(size);
}
void* operator new[](std::size_t size) {
    return countedAllocate(size);
}
void operator delete(void* pointer) noexcept {
    countedFree(pointer);
}
void operator delete[](void* pointer) noexcept {
    countedFree(pointer);
}
void operator delete(void* pointer, std::size_t) noexcept {
    countedFree(pointer);
}
void operator delete[](void* pointer, std::size_t) noexcept {
    countedFree(pointer);
}

namespace {

using namespace nacre;

constexpr int kQuads = 224; // 2 * 224^2 = 100 352 triangles
constexpr float kFactor = 0.05f;
const scene::PerlinNoiseParams kNoise{8.0f, 6, 1};

scene::Primitive plane() {
    scene::Primitive p;
    p.texCoords.resize(1);
    for (int j = 0; j <= kQuads; ++j)
        for (int i = 0; i <= kQuads; ++i) {
            const float x = static_cast<float>(i) / kQuads, z = static_cast<float>(j) / kQuads;
            p.positions.push_back({x, 0.0f, z});
            p.normals.push_back({0, 1, 0});
            p.texCoords[0].push_back({x, z});
        }
    const auto at = [](int i, int j) { return static_cast<std::uint32_t>(j * (kQuads + 1) + i); };
    for (int j = 0; j < kQuads; ++j)
        for (int i = 0; i < kQuads; ++i)
            p.indices.insert(p.indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j), at(i + 1, j),
                                               at(i, j + 1), at(i + 1, j + 1)});
    return p;
}

template <typename T> std::size_t bytes(const std::vector<T>& v) {
    return v.size() * sizeof(T);
}

void BM_Displace(benchmark::State& state, scene::Displacement::Scheme scheme) {
    const int levels = static_cast<int>(state.range(0));
    const scene::Primitive input = plane();
    scene::Displacement displacement;
    displacement.procedural = kNoise;
    displacement.factor = kFactor;
    displacement.subdivisions = levels;
    displacement.scheme = scheme;
    const scene::Scene scene;
    geometry::DisplacementOptions options;
    options.maxTriangles = UINT64_MAX; // the benchmark measures past the default 20 million

    scene::Primitive output;
    std::size_t peak = 0;
    for (auto _ : state) {
        state.PauseTiming();
        output = scene::Primitive{};
        scene::Primitive primitive = input;
        const std::size_t before = liveBytes.load();
        peakBytes = before;
        state.ResumeTiming();
        geometry::displacePrimitive(primitive, displacement, scene, -1, options);
        state.PauseTiming();
        peak = std::max(peak, peakBytes.load() - before);
        output = std::move(primitive);
        state.ResumeTiming();
    }

    const geometry::PerlinNoise noise(kNoise.seed);
    const auto field = [&](const glm::vec3& p) {
        return kFactor * noise.fractal({p.x, p.z}, kNoise.frequency, kNoise.octaves);
    };
    double worst = 0.0, sum = 0.0;
    std::size_t samples = 0;
    const auto sample = [&](const glm::vec3& p) {
        const double d = std::abs(static_cast<double>(p.y) - field(p));
        worst = std::max(worst, d);
        sum += d;
        ++samples;
    };
    for (const glm::vec3& p : output.positions) sample(p);
    for (std::size_t f = 0; f < output.triangleCount(); ++f) {
        const glm::vec3 a = output.positions[output.indices[3 * f]],
                        b = output.positions[output.indices[3 * f + 1]],
                        c = output.positions[output.indices[3 * f + 2]];
        sample((a + b + c) / 3.0f);
        sample(0.5f * (a + b));
        sample(0.5f * (b + c));
        sample(0.5f * (c + a));
    }
    const std::size_t meshBytes = bytes(output.positions) + bytes(output.normals) + bytes(output.tangents) +
                                  bytes(output.colors) + bytes(output.indices) +
                                  (output.texCoords.empty() ? 0 : bytes(output.texCoords[0]));
    state.counters["triangles"] = static_cast<double>(output.triangleCount());
    state.counters["vertices"] = static_cast<double>(output.vertexCount());
    state.counters["peak_MiB"] = static_cast<double>(peak) / (1024.0 * 1024.0);
    state.counters["mesh_MiB"] = static_cast<double>(meshBytes) / (1024.0 * 1024.0);
    state.counters["max_dist"] = worst;
    state.counters["mean_dist"] = sum / static_cast<double>(samples);
}

void levels(benchmark::internal::Benchmark* b) {
    b->Unit(benchmark::kMillisecond)->UseRealTime();
    for (int n = 0; n <= 4; ++n) {
        b->Arg(n);
    }
    b->Iterations(
        1); // level 4 takes seconds; the table reports one run each (repeat with --benchmark_repetitions)
}

BENCHMARK_CAPTURE(BM_Displace, Loop, scene::Displacement::Scheme::Loop)->Apply(levels);
BENCHMARK_CAPTURE(BM_Displace, Linear, scene::Displacement::Scheme::Linear)->Apply(levels);

} // namespace

BENCHMARK_MAIN();
