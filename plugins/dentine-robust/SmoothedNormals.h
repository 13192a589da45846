#pragma once
// The surface normal seen at a scale: the area-weighted face normals of the mesh, splatted
// onto a grid, blurred, and read back at each vertex. The enamel is offset along these
// directions rather than its vertex normals: a scan's normals change at the scale of its
// triangles, while an offset by t only stays free of folds where its directions turn by less
// than about one radian over a distance t. Spatial rather than along the surface, so it costs
// the same for any scale; where the two sides of a thin wall cancel, the vertex keeps its own.

#include "opal/mesh/MeshAdjacency.h"
#include "opal/mesh/MeshGeometry.h"
#include "opal/mesh/ToothMesh.h"

#include <glm/vec3.hpp>

#include <vector>

namespace opal::dentine {

// What the smoothing spreads: the area-weighted normals of the mesh's faces (or of `faces`, around
// an edit) at their centres and the box of their corners, found once for every scale asked (a build
// asks two), and the mesh's mean edge length.
struct FaceNormalSamples {
    std::vector<ToothMesh::FaceHandle> faces;
    std::vector<glm::dvec3> centre, area_normal;  // per face of `faces`
    Aabb bounds;
    double mean_edge_length = 0.0;
};
FaceNormalSamples faceNormalSamples(const ToothMesh& mesh, const MeshAdjacency& adjacency,
                                    const std::vector<ToothMesh::FaceHandle>& faces = {});

// Unit outward normals, one per vertex in vertex order, averaged with a Gaussian-like weight of
// standard deviation about `scale` (mm), from the samples' faces, and read only at the vertices
// marked in `wanted` (the others get their own normal).
std::vector<glm::dvec3> smoothedNormals(const ToothMesh& mesh, const FaceNormalSamples& samples, double scale,
                                        const std::vector<char>& wanted = {});

}  // namespace opal::dentine
