#pragma once
// Measurements of a mesh that the scene, the camera and the layer model need.

#include "opal/mesh/ToothMesh.h"

#include <glm/vec3.hpp>

#include <limits>

namespace opal {

struct Aabb {
    glm::dvec3 min{std::numeric_limits<double>::max()};
    glm::dvec3 max{std::numeric_limits<double>::lowest()};

    bool empty() const { return min.x > max.x; }
    void extend(const glm::dvec3& p);
    void extend(const Aabb& other);
    glm::dvec3 centre() const { return 0.5 * (min + max); }
    glm::dvec3 extent() const { return max - min; }
    double diagonal() const;
};

Aabb boundingBox(const ToothMesh& mesh);

// The area-weighted centroid of the surface: unlike the vertex mean it does not move when a
// scanner samples one side of the tooth more densely than the other.
glm::dvec3 surfaceBarycentre(const ToothMesh& mesh);

double surfaceArea(const ToothMesh& mesh);

// Recomputes face normals and area-weighted vertex normals from the winding.
void recomputeNormals(ToothMesh& mesh);

inline glm::dvec3 toGlm(const OpenMesh::Vec3f& p) { return {p[0], p[1], p[2]}; }

}  // namespace opal
