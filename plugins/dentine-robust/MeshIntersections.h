#pragma once
// Which faces of a mesh intersect one another, or another mesh (other than along the edges and
// corners they share), by CGAL with exact predicates.

#include "opal/mesh/MeshAdjacency.h"
#include "opal/mesh/ToothMesh.h"

#include <utility>
#include <vector>

namespace opal::dentine {

using FacePair = std::pair<ToothMesh::FaceHandle, ToothMesh::FaceHandle>;

// Among `faces` only (a pair is reported when both faces are in the set).
std::vector<FacePair> selfIntersections(const ToothMesh& mesh, const std::vector<ToothMesh::FaceHandle>& faces);

std::vector<FacePair> selfIntersections(const ToothMesh& mesh);

// The pairs with a face among `moved` and the other among `moved` or `scope`: after some faces
// moved, the crossings that can have appeared, at a cost that follows `moved` (only the faces of
// `scope` whose boxes share a cell of a grid with a moved face's box are tested). `neighbourhoods`,
// the mesh's own if at hand: the scope's boxes are then found from its faces' corners, without
// walking the mesh's half-edges.
std::vector<FacePair> selfIntersectionsOf(const ToothMesh& mesh, const std::vector<ToothMesh::FaceHandle>& moved,
                                          const std::vector<ToothMesh::FaceHandle>& scope, const MeshAdjacency* neighbourhoods = nullptr);

// The faces among `faces` of `inner` that intersect or touch a face of `outer`.
std::vector<ToothMesh::FaceHandle> facesCrossing(const ToothMesh& inner, const std::vector<ToothMesh::FaceHandle>& faces,
                                                 const ToothMesh& outer);

}  // namespace opal::dentine
