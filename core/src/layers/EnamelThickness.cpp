#include "opal/layers/EnamelThickness.h"

#include "opal/mesh/MeshGeometry.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <limits>

namespace opal::layers {

EnamelThickness defaultEnamelThickness(ToothType type) {
    switch (type) {
        case ToothType::Incisor: return {0.3, 1.0};
        case ToothType::Canine: return {0.3, 1.3};
        case ToothType::Premolar: return {0.4, 1.6};
        case ToothType::Molar: return {0.5, 2.0};
    }
    return {0.5, 2.0};
}

namespace {
// Eq. 5 at height y along the axis, between the ends y_min and y_max.
double thicknessAtHeight(double y, double y_min, double y_max, const EnamelThickness& range) {
    const double l_y = y_max - y_min;
    if (!(l_y > 0.0)) return range.t_min_mm;
    const double height = std::clamp((y - y_min) / l_y, 0.0, 1.0);
    return range.t_min_mm + (range.t_max_mm - range.t_min_mm) * height;
}
}  // namespace

double enamelThicknessAt(const ToothFrame& frame, const EnamelThickness& range, const glm::dvec3& position) {
    return thicknessAtHeight(frame.toFrame(position).y, frame.min.y, frame.max.y, range);
}

std::vector<double> enamelThickness(const ToothMesh& mesh, const ToothFrame& frame, const EnamelThickness& range) {
    std::vector<double> thickness(mesh.n_vertices());
    for (const auto v : mesh.vertices()) thickness[v.idx()] = enamelThicknessAt(frame, range, toGlm(mesh.point(v)));
    return thickness;
}

std::vector<double> enamelThickness(const ToothMesh& mesh, const glm::dvec3& height_axis, const EnamelThickness& range) {
    const glm::dvec3 y_axis = glm::normalize(height_axis);  // as the frame's, so that the heights are the frame's y
    std::vector<double> height(mesh.n_vertices());
    double y_min = std::numeric_limits<double>::max(), y_max = std::numeric_limits<double>::lowest();
    for (const auto v : mesh.vertices()) {
        const double y = glm::dot(toGlm(mesh.point(v)), y_axis);
        height[v.idx()] = y, y_min = std::min(y_min, y), y_max = std::max(y_max, y);
    }
    for (double& y : height) y = thicknessAtHeight(y, y_min, y_max, range);
    return height;
}

}  // namespace opal::layers
