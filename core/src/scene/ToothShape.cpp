#include "opal/scene/ToothShape.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace opal {

namespace {

// The end slice: an incisor's last 1.2 mm is a blade at any tilt of the estimated axis (over
// 2.5 mm a tilted slice took in the crown's thick middle).
constexpr double end_length_mm = 1.2;

struct Extents {
    double along_major = 0.0, along_minor = 0.0;
};

// The extents of 2D points along their principal directions (the covariance's eigenvectors).
Extents principalExtents(const std::vector<glm::dvec2>& points) {
    if (points.size() < 3) return {};
    glm::dvec2 mean(0.0);
    for (const glm::dvec2& p : points) mean += p;
    mean /= double(points.size());
    double xx = 0.0, xy = 0.0, yy = 0.0;
    for (const glm::dvec2& p : points) {
        const glm::dvec2 d = p - mean;
        xx += d.x * d.x, xy += d.x * d.y, yy += d.y * d.y;
    }
    const double angle = 0.5 * std::atan2(2.0 * xy, xx - yy);
    const glm::dvec2 major(std::cos(angle), std::sin(angle)), minor(-major.y, major.x);
    double low[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
    double high[2] = {std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
    for (const glm::dvec2& p : points) {
        const double a = glm::dot(p, major), b = glm::dot(p, minor);
        low[0] = std::min(low[0], a), high[0] = std::max(high[0], a);
        low[1] = std::min(low[1], b), high[1] = std::max(high[1], b);
    }
    Extents e{high[0] - low[0], high[1] - low[1]};
    if (e.along_minor > e.along_major) std::swap(e.along_major, e.along_minor);
    return e;
}

std::string mm(double value) {
    char text[16];
    std::snprintf(text, sizeof text, "%.1f", value);
    return text;
}

}  // namespace

ToothShape measureToothShape(const ToothMesh& mesh, const glm::dvec3& height_axis, double scale) {
    ToothShape shape;
    if (mesh.n_vertices() == 0 || glm::length(height_axis) == 0.0) return shape;
    const glm::dvec3 up = glm::normalize(height_axis);
    const glm::dvec3 side = glm::normalize(glm::cross(up, std::abs(up.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
    const glm::dvec3 front = glm::cross(up, side);
    std::vector<glm::dvec2> across;
    std::vector<double> height;
    across.reserve(mesh.n_vertices()), height.reserve(mesh.n_vertices());
    for (const auto v : mesh.vertices()) {
        const auto& q = mesh.point(v);
        const glm::dvec3 p = scale * glm::dvec3(q[0], q[1], q[2]);
        across.emplace_back(glm::dot(p, side), glm::dot(p, front));
        height.push_back(glm::dot(p, up));
    }
    const auto [lowest, highest] = std::minmax_element(height.begin(), height.end());
    shape.height_mm = *highest - *lowest;
    const Extents whole = principalExtents(across);
    shape.width_mm = whole.along_major, shape.depth_mm = whole.along_minor;
    // Both ends: the estimated axis may point either way (a crown shell's open cervical end and
    // its incisal edge look alike to it).
    const double slice = std::min(end_length_mm, 0.3 * shape.height_mm);
    for (const bool top : {true, false}) {
        std::vector<glm::dvec2> end;
        for (std::size_t i = 0; i < height.size(); ++i)
            if (top ? height[i] >= *highest - slice : height[i] <= *lowest + slice) end.push_back(across[i]);
        const Extents e = principalExtents(end);
        (top ? shape.top_end : shape.bottom_end) = {e.along_major, e.along_minor};
    }
    return shape;
}

InferredKind inferToothKind(const ToothShape& s) {
    InferredKind kind;
    const ToothShape::End& flatter = s.top_end.flatness() < s.bottom_end.flatness() ? s.top_end : s.bottom_end;
    const ToothShape::End& crown_end = s.top_end;  // where the estimated axis puts the crown
    if (s.width_mm >= 9.5) {
        // (First: a molar's roots end flat too.)
        kind.type = ToothType::Molar;
        kind.reason = "a crown " + mm(s.width_mm) + " x " + mm(s.depth_mm) + " mm across";
    } else if (flatter.flatness() < 0.45) {
        kind.type = ToothType::Incisor;
        kind.jaw = s.width_mm >= 7.0 ? Jaw::Upper : Jaw::Lower;
        kind.reason = "ends in a blade " + mm(flatter.width_mm) + " mm wide, " + mm(flatter.depth_mm) + " mm thick; " +
                      mm(s.width_mm) + " mm wide (" + (kind.jaw == Jaw::Upper ? "an upper" : "a lower") + " incisor's width)";
    } else if (crown_end.width_mm < 0.6 * s.width_mm) {
        kind.type = ToothType::Canine;
        kind.reason = "ends in one point (" + mm(crown_end.width_mm) + " mm of its " + mm(s.width_mm) + " mm width)";
    } else {
        kind.type = ToothType::Premolar;
        kind.reason = "a crown " + mm(s.width_mm) + " mm across, its end as wide (two cusps)";
    }
    return kind;
}

}  // namespace opal
