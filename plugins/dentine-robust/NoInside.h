#pragma once
// Where a scan bounds no solid, and the dentine there is left out. A scan that passes through
// itself (a stone model's broken cast base) or folds flat onto itself (a flap of an intraoral
// scan's gum cut, two faces lying on each other back to back) has no inside at those places: any
// surface that follows it at a small distance crosses itself or the scan as the scan does. The
// dentine's faces that still cross there after the repair are left out, which is what the
// paper's all-enamel edges (§2.4) become where the enamel's room goes to nothing.

#include "opal/mesh/ToothMesh.h"

#include <cstddef>
#include <utility>
#include <vector>

namespace opal::dentine {

// The pairs of faces around a vertex whose normals lie more than acos(cosine) apart: the mesh
// folds back onto itself there (cosine -0.866: a crease sharper than 30 degrees). At a scan's cut
// edge such a flap can meet the rest at a single vertex, so faces sharing a corner count.
std::vector<std::pair<ToothMesh::FaceHandle, ToothMesh::FaceHandle>> foldedCorners(const ToothMesh& mesh,
                                                                                    double cosine = -0.866);

// Deletes the faces marked in `leave_out` (one entry per face), and those around any vertex the
// deletion leaves non-manifold (two or more gaps around it), so that what is left is still a
// manifold mesh; `leave_out` comes back with those marked too. Every vertex stays, with its index
// (one with no face left is isolated), and the faces left keep their order (and their normals
// and colours). Returns how many were left out.
std::size_t leaveOutFaces(ToothMesh& mesh, std::vector<char>& leave_out);

}  // namespace opal::dentine
