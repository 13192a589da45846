// The table of docs/dentine.md: for each scan and each dentine method, the guarantees (a)-(c)
// measured with CGAL (tests/dentine/DentineChecks.h) and the build time (median of three).
//   build/release/bin/opal-dentine-report [--split-labels] [SCAN...]
// With no SCAN: the bundled samples and the shared scans that are there. --split-labels splits
// segmented scans by their label colours first (as opal-render --split-labels) and gives a row
// for each tooth region.

#include "DentineChecks.h"
#include "ToothEdits.h"

#include "opal/app/SceneLoading.h"
#include "opal/plugin/PluginRegistry.h"
#include "opal/util/Paths.h"

#include <QCoreApplication>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace {
std::vector<std::filesystem::path> defaultScans() {
    const std::filesystem::path source = OPAL_BENCH_SOURCE_DIR;
    std::vector<std::filesystem::path> scans = {source / "resources/samples/molar_lower_with_roots.ply",
                                                source / "resources/samples/incisor_upper_central_lowpoly.obj"};
    const std::filesystem::path shared = source / ".." / "shared" / "data" / "scans";
    if (std::filesystem::exists(shared))
        for (const auto& entry : std::filesystem::directory_iterator(shared))
            if (entry.path().extension() != ".md") scans.push_back(entry.path());
    std::sort(scans.begin() + 2, scans.end());
    return scans;
}
}  // namespace

int main(int argc, char** argv) {
    QCoreApplication application(argc, argv);  // quiets Qt's warnings about a missing instance
    std::vector<std::filesystem::path> scans;
    bool split_labels = false;
    for (int i = 1; i < argc; ++i) {
        if (std::string(argv[i]) == "--split-labels") split_labels = true;
        else scans.emplace_back(argv[i]);
    }
    if (scans.empty()) scans = defaultScans();
    opal::PluginRegistry plugins;
    plugins.discover(opal::pluginSearchPath());

    std::printf("| scan | triangles | method | (a) crossing pairs | (b) crosses enamel / vertices outside | (c) within ±25%% of t | (c) error p50 / p95 / p99 | (d) faces left out | build ms |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    for (const auto& scan : scans) {
        std::vector<opal::Tooth> teeth;
        if (auto imported = opal::importScans(plugins, {scan}, teeth); !imported) {
            std::fprintf(stderr, "%s\n", imported.error().c_str());
            continue;
        }
        if (split_labels) {
            std::vector<opal::Tooth> regions;
            for (const opal::Tooth& surface : teeth) {
                auto split = opal::splitByLabels(surface);
                if (!split) {
                    regions.push_back(surface);
                    continue;
                }
                for (opal::Tooth& region : *split)
                    if (region.role() == opal::SurfaceRole::Tooth) regions.push_back(std::move(region));
            }
            teeth = std::move(regions);
        }
        for (const char* method : {"robust", "scaling"}) {
            std::vector<double> times;
            std::vector<opal::Tooth> built;
            bool failed = false;
            for (int run = 0; run < 3 && !failed; ++run) {
                // Each run's enamel a nanometre thicker than the run's before: a full build each
                // time. (Counted per scan, so that a scan's figures do not hang on which scans
                // came before it: the stone arch's repair, around its own crossings, leaves out 96
                // or 104 faces as t changes by a few nanometres.)
                built = opal::checks::thickened(teeth, run + 1);
                const auto start = std::chrono::steady_clock::now();
                auto status = opal::buildDentine(plugins, built, method);
                times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
                if (!status) std::fprintf(stderr, "%s: %s\n", scan.filename().c_str(), status.error().c_str()), failed = true;
            }
            if (failed) continue;
            std::sort(times.begin(), times.end());
            // The largest part of a scan stands for it (the others are scan fragments); split by
            // labels, every tooth region does.
            std::vector<const opal::Tooth*> reported;
            if (split_labels)
                for (const opal::Tooth& tooth : built) reported.push_back(&tooth);
            else
                reported.push_back(&*std::max_element(built.begin(), built.end(), [](const auto& a, const auto& b) {
                    return a.enamel().n_faces() < b.enamel().n_faces();
                }));
            for (const opal::Tooth* tooth : reported) {
                const opal::checks::DentineChecks g = opal::checks::checkDentine(*tooth, *tooth->dentineShared(), true);
                const std::string name = split_labels ? scan.filename().string() + " " + tooth->name() : scan.filename().string();
                const std::string crosses = g.crosses_enamel ? "yes (" + std::to_string(g.enamel_crossing_faces) + ")" : "no";
                std::printf("| %s | %zu | %s | %zu | %s / %zu%s | %.1f%% of %zu | %.3f / %.3f / %.3f | %zu | %.0f |\n",
                            name.c_str(), tooth->enamel().n_faces(), method, g.self_intersections,
                            crosses.c_str(), g.outside, g.enamel_has_inside ? "" : " (sheet)",
                            100.0 * g.within_quarter_fraction, g.checked_for_distance, g.error_p50, g.error_p95,
                            g.error_p99, g.left_out_faces, times[times.size() / 2]);
            }
            std::fflush(stdout);
        }
    }
    return 0;
}
