#pragma once
// A tooth's own frame (section 2.3): the height axis y from the cervical end to the occlusal or
// incisal end, and two axes x, z across it. The paper's equations 5-8 are written in this frame
// with its bounding box, so that they hold for a scan in any orientation.

#include "opal/scene/Tooth.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace opal::layers {

struct ToothFrame {
    glm::dvec3 x_axis{1, 0, 0}, y_axis{0, 1, 0}, z_axis{0, 0, 1};  // orthonormal, y = height axis
    glm::dvec3 min{0.0}, max{0.0};                                  // bounding box in frame coordinates
    glm::dvec3 barycentre{0.0};                                     // in frame coordinates

    glm::dvec3 toFrame(const glm::dvec3& p) const { return {glm::dot(p, x_axis), glm::dot(p, y_axis), glm::dot(p, z_axis)}; }
    glm::dvec3 fromFrame(const glm::dvec3& q) const { return q.x * x_axis + q.y * y_axis + q.z * z_axis; }
    glm::dvec3 extent() const { return max - min; }
};

// The frame of a mesh about a height axis (unit). x is the horizontal axis along which the mesh
// is widest, so the frame follows the tooth rather than the scanner's axes.
ToothFrame toothFrame(const ToothMesh& mesh, const glm::dvec3& height_axis);

}  // namespace opal::layers
