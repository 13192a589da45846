#include "opal/layers/ToothFrame.h"

#include "opal/mesh/MeshGeometry.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <cmath>

namespace opal::layers {

ToothFrame toothFrame(const ToothMesh& mesh, const glm::dvec3& height_axis) {
    ToothFrame frame;
    frame.y_axis = glm::normalize(height_axis);
    // The widest horizontal direction: the principal axis of the vertices projected onto the
    // plane across the height axis (2x2 covariance, in closed form).
    const glm::dvec3 helper = std::abs(frame.y_axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 0, 1);
    const glm::dvec3 u = glm::normalize(glm::cross(frame.y_axis, helper));
    const glm::dvec3 w = glm::cross(u, frame.y_axis);
    glm::dvec3 mean(0.0);
    for (const auto v : mesh.vertices()) mean += toGlm(mesh.point(v));
    mean /= static_cast<double>(std::max<std::size_t>(1, mesh.n_vertices()));
    double cuu = 0, cww = 0, cuw = 0;
    for (const auto v : mesh.vertices()) {
        const glm::dvec3 d = toGlm(mesh.point(v)) - mean;
        const double a = glm::dot(d, u), b = glm::dot(d, w);
        cuu += a * a, cww += b * b, cuw += a * b;
    }
    const double angle = 0.5 * std::atan2(2.0 * cuw, cuu - cww);
    frame.x_axis = std::cos(angle) * u + std::sin(angle) * w;
    frame.z_axis = glm::cross(frame.x_axis, frame.y_axis);
    frame.min = glm::dvec3(std::numeric_limits<double>::max());
    frame.max = glm::dvec3(std::numeric_limits<double>::lowest());
    for (const auto v : mesh.vertices()) {
        const glm::dvec3 q = frame.toFrame(toGlm(mesh.point(v)));
        frame.min = glm::min(frame.min, q);
        frame.max = glm::max(frame.max, q);
    }
    frame.barycentre = frame.toFrame(surfaceBarycentre(mesh));
    return frame;
}

}  // namespace opal::layers
