#include "opal/mesh/SurfacePick.h"

#include "opal/mesh/MeshGeometry.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace opal {

std::optional<SurfaceHit> firstHit(const ToothMesh& mesh, const glm::dvec3& origin, const glm::dvec3& direction) {
    std::optional<SurfaceHit> nearest;
    for (const auto face : mesh.faces()) {
        glm::dvec3 corner[3];
        int k = 0;
        for (const auto v : mesh.fv_range(face)) {
            if (k == 3) break;
            corner[k++] = toGlm(mesh.point(v));
        }
        if (k != 3) continue;
        const glm::dvec3 edge1 = corner[1] - corner[0], edge2 = corner[2] - corner[0];
        const glm::dvec3 p = glm::cross(direction, edge2);
        const double determinant = glm::dot(edge1, p);
        if (std::abs(determinant) < 1e-14) continue;  // parallel, or a degenerate triangle
        const double inverse = 1.0 / determinant;
        const glm::dvec3 s = origin - corner[0];
        const double u = glm::dot(s, p) * inverse;
        if (u < 0.0 || u > 1.0) continue;
        const glm::dvec3 q = glm::cross(s, edge1);
        const double v = glm::dot(direction, q) * inverse;
        if (v < 0.0 || u + v > 1.0) continue;
        const double t = glm::dot(edge2, q) * inverse;
        if (t <= 0.0 || (nearest && t >= nearest->distance)) continue;
        nearest = SurfaceHit{origin + t * direction, t, face.idx()};
    }
    return nearest;
}

}  // namespace opal
