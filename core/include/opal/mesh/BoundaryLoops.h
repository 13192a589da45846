#pragma once
// The holes of an open scan: a crown shell's cervical margin, an arch's open base, a scanner's
// gaps. Each loop lists its vertices in the direction of the boundary halfedges, so that a
// triangle (loop[i], loop[j], loop[k]) with i < j < k closes the hole with the winding of the
// surface around it.

#include "opal/mesh/ToothMesh.h"

#include <glm/vec3.hpp>

#include <array>
#include <vector>

namespace opal {

struct BoundaryLoop {
    std::vector<ToothMesh::VertexHandle> vertices;
    glm::dvec3 centroid{0.0};       // the mean of the loop's vertices: the fan's centre
    glm::dvec3 newell_normal{0.0};  // the cap's outward normal times twice its area
    double length = 0.0;            // the loop's perimeter
};

std::vector<BoundaryLoop> boundaryLoops(const ToothMesh& mesh);

// Triangles that close the loop, as indices into loop.vertices, wound like the surface. Up to
// 160 corners, the triangulation of least area, which spans a loop far out of its plane (a crown
// split from an arch) like a soap film; longer loops, ear clipping in the plane of the loop's
// Newell normal, so that a horseshoe-shaped cut (the open top of an arch model) is covered once,
// where a fan from its centroid would fold over itself. Where the projected loop crosses itself
// no ear may exist; the sharpest corner is then cut anyway, so that every loop is closed.
std::vector<std::array<std::uint32_t, 3>> capTriangles(const ToothMesh& mesh, const BoundaryLoop& loop);

// The enclosed volume of the surface closed by centroid fans over its holes: positive when the
// winding is counter-clockwise seen from outside. For an open shell it does not depend on
// where the origin is, as the volume of the open surface alone would. (A fan that folds over
// itself still closes the surface: the signed volume is the same for any cap on the same loop.)
double cappedSignedVolume(const ToothMesh& mesh);

}  // namespace opal
