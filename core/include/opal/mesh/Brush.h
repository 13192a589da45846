#pragma once
// A brush stroke on a surface: the vertices within `radius` of a centre pushed along their
// normals by up to `depth` (negative: pulled in), with a smooth cosine fall-off to nothing at the
// radius. The mesh keeps its vertices and triangles; normals are recomputed.

#include "opal/mesh/ToothMesh.h"

#include <glm/vec3.hpp>

namespace opal {

ToothMesh brushed(const ToothMesh& mesh, const glm::dvec3& centre, double radius, double depth);

}  // namespace opal
