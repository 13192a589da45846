#include "opal/scene/ScanSize.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

namespace opal {

namespace {

constexpr double largest_tooth_crown_mm = 20.0;
constexpr double largest_tooth_mm = 40.0;
constexpr double largest_arch_mm = 100.0;
constexpr double smallest_mm = 2.0;
// What a scan typically measures, to choose between the units that would all make it plausible.
constexpr double typical_crown_mm = 8.0;
constexpr double typical_arch_mm = 60.0;

std::string millimetres(double value) {
    char text[32];
    std::snprintf(text, sizeof text, value < 10.0 ? "%.2f" : "%.1f", value);
    return text;
}

}  // namespace

ScanSize checkScanSize(const std::vector<const ToothMesh*>& surfaces) {
    ScanSize size;
    glm::dvec3 low(std::numeric_limits<double>::max()), high(std::numeric_limits<double>::lowest());
    std::size_t with_points = 0;
    for (const ToothMesh* mesh : surfaces) {
        if (!mesh || mesh->n_vertices() == 0) continue;
        ++with_points;
        for (const auto v : mesh->vertices()) {
            const auto& p = mesh->point(v);
            for (int k = 0; k < 3; ++k) {
                low[k] = std::min(low[k], double(p[k]));
                high[k] = std::max(high[k], double(p[k]));
            }
        }
    }
    if (with_points == 0) return size;
    std::array<double, 3> extent = {high.x - low.x, high.y - low.y, high.z - low.z};
    std::sort(extent.begin(), extent.end());  // smallest first
    const double smallest = extent[0], middle = extent[1], largest = extent[2];
    // An arch or cast spreads in two directions over a small height; a tooth, even a crown cut
    // flat, does not (its crown is about as high as it is wide, or a root makes it long).
    size.arch = with_points >= 3 || (middle >= 0.6 * largest && smallest < 0.6 * middle);
    auto plausibleAt = [&](double scale) {
        if (largest * scale < smallest_mm) return false;
        if (size.arch) return largest * scale <= largest_arch_mm;
        return middle * scale <= largest_tooth_crown_mm && largest * scale <= largest_tooth_mm;
    };
    size.extent_mm = size.arch ? largest : middle;
    size.plausible = plausibleAt(1.0);
    if (size.plausible) return size;
    // The units files come in: metres, centimetres, inches, tenths of a millimetre, micrometres,
    // or ten, a hundred, a thousand times too large.
    const double typical = size.arch ? typical_arch_mm : typical_crown_mm;
    double best = 1.0, best_distance = std::numeric_limits<double>::infinity();
    for (const double scale : {1000.0, 25.4, 10.0, 0.1, 0.01, 0.001}) {
        if (!plausibleAt(scale)) continue;
        const double distance = std::abs(std::log(size.extent_mm * scale / typical));
        if (distance < best_distance) {
            best = scale;
            best_distance = distance;
        }
    }
    size.suggested_scale = best;
    const std::string what = size.arch ? "an arch" : "a single tooth";
    if (largest < smallest_mm)
        size.problem = millimetres(largest) + " mm across, smaller than any tooth (at least " + millimetres(smallest_mm) + " mm)";
    else if (size.arch)
        size.problem = millimetres(largest) + " mm across, larger than any arch (up to " + millimetres(largest_arch_mm) + " mm)";
    else
        size.problem = millimetres(middle) + " x " + millimetres(largest) + " mm, larger than any tooth (up to " +
                       millimetres(largest_tooth_crown_mm) + " mm across the crown)";
    size.problem += ": is it in another unit than millimetres?";
    if (best != 1.0) {
        char scale[32];
        std::snprintf(scale, sizeof scale, "%g", best);
        size.problem += std::string(" Scaled by ") + scale + " it would be " + what + " " +
                        millimetres(size.extent_mm * best) + (size.arch ? " mm across" : " mm across its crown");
    }
    return size;
}

ToothMesh scaledMesh(const ToothMesh& mesh, double scale) {
    ToothMesh scaled = mesh;
    for (const auto v : scaled.vertices()) scaled.set_point(v, scaled.point(v) * static_cast<float>(scale));
    return scaled;
}

}  // namespace opal
