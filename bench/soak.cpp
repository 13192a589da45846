// opal-soak: a long run for memory growth. Renders frame after frame of a scan through the
// whole pipeline, with a crown edit (a brush stroke, in and out by turns, and the dentine built
// again) every few frames, as a technician's afternoon would, and samples the resident memory.
// Exits with status 1 if the memory grew by more than --max-growth-mb between the end of the
// warm-up (the first tenth of the frames) and the last frame.
//   opal-soak [SCAN] [--frames 10000] [--edit-every 10] [--size 320x240] [--dentine scaling|robust]
//             [--max-growth-mb 32]
// Needs an X server, like opal-render (xvfb-run -a, QT_QPA_PLATFORM=xcb).
#include "opal/app/SceneLoading.h"
#include "opal/mesh/Brush.h"
#include "opal/mesh/MeshGeometry.h"
#include "opal/render/OffscreenContext.h"
#include "opal/render/PipelineFactory.h"
#include "opal/util/Paths.h"

#include <QGuiApplication>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

using namespace opal;

namespace {

double residentMegabytes() {
    std::ifstream status("/proc/self/status");
    std::string key;
    double kilobytes = 0.0;
    while (status >> key) {
        if (key == "VmRSS:") {
            status >> kilobytes;
            break;
        }
        status.ignore(1 << 10, '\n');
    }
    return kilobytes / 1024.0;
}

int fail(const std::string& message) {
    std::cerr << "opal-soak: " << message << "\n";
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    int frames = 10000, edit_every = 10, width = 320, height = 240;
    double max_growth_mb = 32.0;
    std::string method = "scaling";
    std::filesystem::path scan;
    for (int i = 1; i < argc; ++i) {
        const std::string argument = argv[i];
        auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
        if (argument == "--frames") frames = std::stoi(next());
        else if (argument == "--edit-every") edit_every = std::stoi(next());
        else if (argument == "--size") std::sscanf(next().c_str(), "%dx%d", &width, &height);
        else if (argument == "--dentine") method = next();
        else if (argument == "--max-growth-mb") max_growth_mb = std::stod(next());
        else scan = argument;
    }
    setDefaultSurfaceFormat();
    QGuiApplication application(argc, argv);
    auto context = OffscreenContext::create();
    if (!context) return fail(context.error());
    PluginRegistry plugins;
    plugins.discover(pluginSearchPath());
    Scene scene;
    if (auto imported = importScans(plugins, {scan.empty() ? bundledSampleScan() : scan}, scene.teeth); !imported)
        return fail(imported.error());
    if (const Status built = buildDentine(plugins, scene.teeth, method); !built) return fail(built.error());
    auto environment = loadEnvironment(plugins, bundledEnvironment());
    if (!environment) return fail(environment.error());
    scene.environment = std::move(environment).value();
    applyStandardView(scene, StandardView::Front, double(width) / height, scene.camera);
    auto renderer = createRenderer((*context)->gl(), plugins);
    if (!renderer) return fail(renderer.error());

    const auto start = std::chrono::steady_clock::now();
    const int warm_up = std::max(frames / 10, 1);
    double warm_mb = 0.0, peak_mb = 0.0;
    int edits = 0;
    std::printf("frame  resident MB  edits\n");
    for (int frame = 1; frame <= frames; ++frame) {
        if (frame % edit_every == 0) {
            // A stroke at a vertex that moves round the crown, pushed out and pulled back by turns.
            const Tooth& tooth = scene.teeth.front();
            const ToothMesh& enamel = tooth.enamel();
            const auto vertex = OpenMesh::VertexHandle(static_cast<int>((std::size_t(edits) * 7919) % enamel.n_vertices()));
            const double depth = (edits % 2 == 0 ? 0.05 : -0.05);
            Tooth edited(tooth.name(), std::make_shared<const ToothMesh>(brushed(enamel, toGlm(enamel.point(vertex)), 1.5, depth)),
                         tooth.type(), tooth.jaw());
            edited.setEnamelThickness(tooth.enamelThickness());
            std::vector<Tooth> teeth{edited};
            if (const Status built = buildDentine(plugins, teeth, method); !built) return fail(built.error());
            scene.teeth = std::move(teeth);
            ++edits;
        }
        scene.camera.orbit(0.01, 0.0);
        // As the viewport draws: what is walked (tables, the light through the teeth's shapes) is
        // walked on workers while the frames go on, and an edit cancels the walk of the last.
        FrameSettings interactive;
        interactive.wait_for_material_tables = false;
        if (auto timing = (*renderer)->render(scene, width, height, interactive); !timing) return fail(timing.error());
        if (frame == warm_up) warm_mb = residentMegabytes();
        if (frame % std::max(frames / 10, 1) == 0 || frame == frames) {
            const double mb = residentMegabytes();
            peak_mb = std::max(peak_mb, mb);
            std::printf("%5d  %11.1f  %5d\n", frame, mb, edits);
            std::fflush(stdout);
        }
    }
    (*renderer)->release();
    const double end_mb = residentMegabytes();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double growth = end_mb - warm_mb;
    std::printf("%d frames, %d edits (%s dentine), %dx%d, in %.0f s: resident %.1f MB after the warm-up, %.1f MB at the "
                "end, peak %.1f MB: growth %.1f MB (limit %.0f)\n",
                frames, edits, method.c_str(), width, height, seconds, warm_mb, end_mb, peak_mb, growth, max_growth_mb);
    return growth > max_growth_mb ? 1 : 0;
}
