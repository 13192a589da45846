#include "opal/layers/EnamelThickness.h"

#include "opal/mesh/MeshGeometry.h"

#include <algorithm>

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

double enamelThicknessAt(const ToothFrame& frame, const EnamelThickness& range, const glm::dvec3& position) {
    const double l_y = frame.extent().y;
    if (!(l_y > 0.0)) return range.t_min_mm;
    const double height = std::clamp((frame.toFrame(position).y - frame.min.y) / l_y, 0.0, 1.0);
    return range.t_min_mm + (range.t_max_mm - range.t_min_mm) * height;
}

std::vector<double> enamelThickness(const ToothMesh& mesh, const ToothFrame& frame, const EnamelThickness& range) {
    std::vector<double> thickness(mesh.n_vertices());
    for (const auto v : mesh.vertices()) thickness[v.idx()] = enamelThicknessAt(frame, range, toGlm(mesh.point(v)));
    return thickness;
}

}  // namespace opal::layers
