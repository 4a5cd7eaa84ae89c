// nacre-bench: object BVH build and frustum culling against brute force over the same box-plane
// test, for 10^3 to 10^6 objects in uniform and clustered layouts, with about 1%, 10%, 50% and 100%
// of them in view.
//
//   build/bin/nacre-bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//       --benchmark_out=bench.json --benchmark_out_format=json
//   python3 apps/bench/table.py bench.json      # the table docs/spatial.md shows
//
// Layouts: n boxes of half size 0.1 to 0.5 in the cube [-L, L]^3, L = n^(1/3) (one object per 8 unit
// cubes, whatever n); "clustered": sqrt(n) Gaussian clusters (sigma L / 20) at uniform centers.
// Frusta: a perspective camera (aspect 16:9, infinite far plane) at (0.1 L, 0.05 L, 1.2 L) turned a
// little off the -Z axis; its vertical field of view is searched (bisection, brute-force counts) until
// the visible fraction is the target's. 100% is the narrowest view that sees everything, so its
// planes graze the scene and the BVH cannot accept the root whole.

#include "math/Frustum.h"
#include "math/Projection.h"
#include "spatial/ObjectBvh.h"

#include <benchmark/benchmark.h>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using nacre::spatial::BoxD;

enum class Layout { Uniform, Clustered };
const char* layoutName(Layout layout) {
    return layout == Layout::Uniform ? "uniform" : "clustered";
}

std::vector<BoxD> makeBoxes(Layout layout, std::size_t n) {
    std::mt19937_64 rng(0x5eed + n + (layout == Layout::Clustered ? 1 : 0));
    const double extent = std::cbrt(static_cast<double>(n));
    std::uniform_real_distribution<double> position(-extent, extent), size(0.1, 0.5);
    std::vector<glm::dvec3> centers;
    if (layout == Layout::Clustered) {
        const auto clusters = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
        for (std::size_t c = 0; c < clusters; ++c)
            centers.push_back({position(rng), position(rng), position(rng)});
    }
    std::normal_distribution<double> spread(0.0, extent / 20.0);
    std::vector<BoxD> boxes(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 c =
            layout == Layout::Uniform
                ? glm::dvec3(position(rng), position(rng), position(rng))
                : centers[i % centers.size()] + glm::dvec3(spread(rng), spread(rng), spread(rng));
        const glm::dvec3 half(size(rng), size(rng), size(rng));
        boxes[i] = {c - half, c + half};
    }
    return boxes;
}

struct Camera {
    glm::dvec3 eye;
    nacre::math::Frustum frustum;
};

Camera cameraWithFov(double extent, float yfov) {
    Camera camera;
    camera.eye = glm::dvec3(0.1 * extent, 0.05 * extent, 1.2 * extent);
    const glm::dmat4 rotation =
        glm::rotate(glm::rotate(glm::dmat4(1.0), 0.12, glm::dvec3(0, 1, 0)), -0.07, glm::dvec3(1, 0, 0));
    const glm::mat3 cameraFromWorld(glm::transpose(glm::dmat3(rotation)));
    const glm::mat4 viewProjection =
        nacre::math::perspectiveReversedZ(yfov, 16.0f / 9.0f, 0.1f, std::nullopt) *
        glm::mat4(cameraFromWorld);
    camera.frustum = nacre::math::frustumFromViewProjection(viewProjection);
    return camera;
}

std::size_t bruteCount(const std::vector<BoxD>& boxes, const Camera& camera) {
    std::vector<std::uint32_t> visible;
    nacre::spatial::cullBruteForce(boxes, camera.frustum, camera.eye, visible);
    return visible.size();
}

// The field of view whose visible fraction is closest to `fraction` (100%: the narrowest that sees all).
Camera cameraForFraction(const std::vector<BoxD>& boxes, double fraction) {
    const double extent = std::cbrt(static_cast<double>(boxes.size()));
    const auto target = static_cast<std::size_t>(std::llround(fraction * static_cast<double>(boxes.size())));
    float lo = 1e-4f, hi = 3.13f;
    for (int i = 0; i < 40; ++i) {
        const float mid = 0.5f * (lo + hi);
        if (bruteCount(boxes, cameraWithFov(extent, mid)) >= target)
            hi = mid;
        else
            lo = mid;
    }
    return cameraWithFov(extent, hi);
}

struct Scene {
    std::vector<BoxD> boxes;
    nacre::spatial::ObjectBvh bvh;
    std::map<int, Camera> cameras; // by visible percentage
};

Scene& scene(Layout layout, std::size_t n) {
    static std::map<std::pair<int, std::size_t>, std::unique_ptr<Scene>> cache;
    auto& entry = cache[{static_cast<int>(layout), n}];
    if (!entry) {
        entry = std::make_unique<Scene>();
        entry->boxes = makeBoxes(layout, n);
        entry->bvh.build(entry->boxes);
    }
    return *entry;
}

const Camera& camera(Scene& s, int percent) {
    auto found = s.cameras.find(percent);
    if (found == s.cameras.end())
        found = s.cameras.emplace(percent, cameraForFraction(s.boxes, percent / 100.0)).first;
    return found->second;
}

void buildBenchmark(benchmark::State& state, Layout layout, std::size_t n) {
    const std::vector<BoxD> boxes = makeBoxes(layout, n);
    nacre::spatial::ObjectBvh bvh;
    for (auto _ : state) {
        bvh.build(boxes);
        benchmark::DoNotOptimize(bvh.nodes().data());
    }
    state.counters["nodes"] = static_cast<double>(bvh.nodes().size());
    state.counters["MiB"] = static_cast<double>(bvh.memoryBytes()) / (1024.0 * 1024.0);
    state.counters["sah"] = nacre::spatial::sahCost(bvh.nodes(), {});
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}

void cullBenchmark(benchmark::State& state, Layout layout, std::size_t n, int percent, bool useBvh) {
    Scene& s = scene(layout, n);
    const Camera& c = camera(s, percent);
    std::vector<std::uint32_t> visible;
    visible.reserve(n);
    nacre::spatial::CullStats stats;
    for (auto _ : state) {
        visible.clear();
        if (useBvh)
            s.bvh.cull(c.frustum, c.eye, visible, &stats);
        else
            nacre::spatial::cullBruteForce(s.boxes, c.frustum, c.eye, visible);
        benchmark::DoNotOptimize(visible.data());
        benchmark::ClobberMemory();
    }
    state.counters["visible"] = static_cast<double>(visible.size()) / static_cast<double>(n);
    if (useBvh) {
        state.counters["nodes"] = static_cast<double>(stats.nodesVisited);
        state.counters["tested"] = static_cast<double>(stats.objectsTested);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}

} // namespace

int main(int argc, char** argv) {
    const std::size_t sizes[] = {1000, 10000, 100000, 1000000};
    const int percents[] = {1, 10, 50, 100};
    for (Layout layout : {Layout::Uniform, Layout::Clustered}) {
        for (std::size_t n : sizes) {
            const std::string suffix = std::string(layoutName(layout)) + "/" + std::to_string(n);
            benchmark::RegisterBenchmark(("build/" + suffix).c_str(), buildBenchmark, layout, n)
                ->Unit(benchmark::kMillisecond);
            for (int percent : percents)
                for (bool useBvh : {false, true})
                    benchmark::RegisterBenchmark(
                        ("cull/" + suffix + "/" + std::to_string(percent) + "%/" + (useBvh ? "bvh" : "brute"))
                            .c_str(),
                        cullBenchmark, layout, n, percent, useBvh)
                        ->Unit(benchmark::kMicrosecond);
        }
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
