#pragma once
// Timings over a run of frames, summarised as min / median / max, and written as JSON.

#include "opal/util/Result.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace opal::render_cli {

struct Summary {
    double min_ms = 0.0, median_ms = 0.0, max_ms = 0.0;
};
Summary summarise(std::vector<double> samples_ms);

struct RunStats {
    std::string gl_renderer;
    std::size_t teeth = 0;
    std::size_t triangles = 0;
    int width = 0, height = 0;
    std::vector<std::pair<std::string, double>> setup_ms;        // "import", "environment", ...
    std::vector<std::string> pass_order;
    std::map<std::string, std::vector<double>> pass_gpu_ms;      // per pass, one sample a frame
    std::vector<double> frame_gpu_ms;                            // sum of the passes' GPU time
    std::vector<double> frame_wall_ms;                           // submit to finish, on the CPU clock
};

// Written to a temporary file and renamed.
Status writeStatsJson(const std::filesystem::path& file, const RunStats& stats);

}  // namespace opal::render_cli
