#include "ToothEdits.h"

#include "opal/layers/ToothFrame.h"
#include "opal/mesh/Brush.h"
#include "opal/mesh/MeshGeometry.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <limits>
#include <memory>
#include <vector>

namespace opal::checks {

Tooth stroked(const Tooth& tooth, double depth) {
    const ToothMesh& mesh = tooth.enamel();
    const layers::ToothFrame frame = layers::toothFrame(mesh, tooth.heightAxis());
    glm::dvec3 centre(0.0);
    double outermost = std::numeric_limits<double>::lowest();
    for (const auto v : mesh.vertices()) {
        const glm::dvec3 q = frame.toFrame(toGlm(mesh.point(v)));
        const double height = (q.y - frame.min.y) / frame.extent().y;
        if (height > 0.7 && height < 0.8 && q.x > outermost) outermost = q.x, centre = toGlm(mesh.point(v));
    }
    std::vector<double> distances;
    for (const auto v : mesh.vertices()) distances.push_back(glm::length(toGlm(mesh.point(v)) - centre));
    std::nth_element(distances.begin(), distances.begin() + std::ptrdiff_t(distances.size() / 20), distances.end());
    const double radius = distances[distances.size() / 20];
    Tooth edited(tooth.name(), std::make_shared<const ToothMesh>(brushed(mesh, centre, radius, depth)), tooth.type(), tooth.jaw());
    edited.setEnamelThickness(tooth.enamelThickness());
    edited.overrideHeightAxis(tooth.heightAxis());
    return edited;
}

std::vector<Tooth> thickened(std::vector<Tooth> teeth, double nanometres) {
    for (Tooth& tooth : teeth) {
        EnamelThickness thickness = tooth.enamelThickness();
        thickness.t_max_mm += 1e-6 * nanometres;
        tooth.setEnamelThickness(thickness);
    }
    return teeth;
}

}  // namespace opal::checks
