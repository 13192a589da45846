#pragma once
// Sculpting a crown: brush dabs on a surface. Every brush acts on the vertices within its radius
// with a smooth cosine fall-off, 1 at the centre and 0 at the radius, so that a stroke leaves no
// ridge at its edge. The mesh keeps its vertices and triangles (the dentine's vertex-for-vertex
// correspondence and the undo history rely on that); normals are recomputed.

#include "opal/mesh/ToothMesh.h"

#include <glm/vec3.hpp>

#include <string_view>

namespace opal {

// Pushes the vertices within `radius` of `centre` along their normals by up to `depth`
// (negative: pulls them in).
ToothMesh brushed(const ToothMesh& mesh, const glm::dvec3& centre, double radius, double depth);

enum class BrushKind {
    Inflate = 1,  // out along the normals (adds material)
    Deflate,      // in along the normals (removes material)
    Smooth,       // towards the mean of the neighbours: takes out bumps and scanner noise
    Flatten,      // onto the plane that fits the surface under the brush (a contact or a facet)
};
std::string_view toString(BrushKind kind);

struct BrushDab {
    BrushKind kind = BrushKind::Inflate;
    glm::dvec3 centre{0.0};
    double radius_mm = 1.0;
    // 0..1. Inflate and deflate move the centre by strength x 10% of the radius per dab; smooth
    // and flatten move a vertex that share of the way to where the brush wants it.
    double strength = 0.5;
};

// The weight of a vertex at `distance` from the centre: 0.5 (1 + cos(pi d / r)) inside, else 0.
double brushFalloff(double distance, double radius);

ToothMesh sculpted(const ToothMesh& mesh, const BrushDab& dab);

}  // namespace opal
