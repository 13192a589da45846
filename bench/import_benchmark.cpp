// Import speed: a 1M-triangle binary STL (a finely tessellated sphere, written once) through the
// scan importer plugin, as opal and opal-render use it, and the clean-up step alone.
//   build/release/bin/opal-bench-import --benchmark_repetitions=5

#include "opal/mesh/MeshCleanup.h"
#include "opal/plugin/PluginRegistry.h"
#include "opal/plugin/ScanImporter.h"
#include "opal/util/Paths.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <fstream>

namespace {

constexpr int segments = 1000, rings = 500;  // 2 * 1000 * 500 = 1,000,000 triangles

std::array<float, 3> spherePoint(int i, int j) {
    const double u = 2.0 * M_PI * i / segments, v = M_PI * (j + 0.5) / (rings + 1);
    return {static_cast<float>(10 * std::cos(u) * std::sin(v)), static_cast<float>(10 * std::sin(u) * std::sin(v)),
            static_cast<float>(10 * std::cos(v))};
}

const std::filesystem::path& millionTriangleStl() {
    static const std::filesystem::path file = [] {
        const auto path = std::filesystem::temp_directory_path() / "opal-bench-1M.stl";
        std::ofstream out(path, std::ios::binary);
        const char header[80] = "opal benchmark sphere";
        out.write(header, 80);
        const std::uint32_t count = 2u * segments * rings;
        out.write(reinterpret_cast<const char*>(&count), 4);
        auto triangle = [&](std::array<float, 3> a, std::array<float, 3> b, std::array<float, 3> c) {
            const float normal[3] = {0, 0, 0};
            const std::uint16_t attributes = 0;
            out.write(reinterpret_cast<const char*>(normal), 12);
            for (const auto& p : {a, b, c}) out.write(reinterpret_cast<const char*>(p.data()), 12);
            out.write(reinterpret_cast<const char*>(&attributes), 2);
        };
        for (int i = 0; i < segments; ++i)
            for (int j = 0; j < rings; ++j) {
                triangle(spherePoint(i, j), spherePoint(i + 1, j), spherePoint(i + 1, j + 1));
                triangle(spherePoint(i, j), spherePoint(i + 1, j + 1), spherePoint(i, j + 1));
            }
        return path;
    }();
    return file;
}

const opal::ScanImporter& importer() {
    static opal::PluginRegistry* registry = [] {
        auto* r = new opal::PluginRegistry;
        r->discover(opal::pluginSearchPath());
        return r;
    }();
    return *registry->scanImporters().at(0);
}

void BM_ImportBinaryStl1M(benchmark::State& state) {
    const auto& file = millionTriangleStl();
    const opal::ScanImporter& stl = importer();
    double read_ms = 0, cleanup_ms = 0;
    for (auto _ : state) {
        auto scan = stl.import(file);
        if (!scan) {
            state.SkipWithError(scan.error().c_str());
            return;
        }
        read_ms += scan->read_ms;
        cleanup_ms += scan->cleanup_ms;
        benchmark::DoNotOptimize(scan->scan.components.front().n_faces());
    }
    state.counters["read_ms"] = read_ms / static_cast<double>(state.iterations());
    state.counters["cleanup_ms"] = cleanup_ms / static_cast<double>(state.iterations());
    state.counters["triangles"] = 2.0 * segments * rings;
}
BENCHMARK(BM_ImportBinaryStl1M)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
