#include "opal/mesh/Brush.h"

#include "opal/mesh/MeshGeometry.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace opal {

ToothMesh brushed(const ToothMesh& mesh, const glm::dvec3& centre, double radius, double depth) {
    ToothMesh result = mesh;
    for (const auto v : mesh.vertices()) {
        const double distance = glm::length(toGlm(mesh.point(v)) - centre);
        if (!(distance < radius)) continue;
        const double falloff = 0.5 * (1.0 + std::cos(M_PI * distance / radius));
        result.set_point(v, mesh.point(v) + static_cast<float>(depth * falloff) * mesh.normal(v));
    }
    recomputeNormals(result);
    return result;
}

}  // namespace opal
