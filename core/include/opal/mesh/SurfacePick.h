#pragma once
// Where a ray first meets a surface: what a click on a tooth points at, for selecting it and
// for placing a brush. A plain loop over the triangles (Moeller-Trumbore): about a millisecond
// for 100k triangles, which a click or a brush dab can afford, with nothing to rebuild after
// each edit.

#include "opal/mesh/ToothMesh.h"

#include <glm/vec3.hpp>

#include <optional>

namespace opal {

struct SurfaceHit {
    glm::dvec3 point{0.0};
    double distance = 0.0;  // along the ray, in units of its direction's length
    int face = -1;
};

// Both sides of every triangle count: a scan's winding is not to be trusted for picking.
std::optional<SurfaceHit> firstHit(const ToothMesh& mesh, const glm::dvec3& origin, const glm::dvec3& direction);

}  // namespace opal
