#pragma once
// Merged scans whose faces carry label colours (segmented intraoral scans: one colour per tooth,
// one for the gingiva) split into one surface per label, so that each tooth gets its own layers
// and the gingiva its own material. A label's faces that are not connected become separate
// regions. Faces keep their colour; vertices on a border between labels are duplicated, one copy
// for each side, so every region is a mesh of its own.

#include "opal/mesh/ToothMesh.h"

#include <vector>

namespace opal {

struct LabelRegion {
    ToothMesh mesh;
    OpenMesh::Vec4uc colour;
    double area_mm2 = 0.0;
};

// How many face colours there are, at most `limit` + 1 (a true-colour scan has thousands).
std::size_t distinctFaceColours(const ToothMesh& mesh, std::size_t limit);

std::size_t distinctVertexColours(const ToothMesh& mesh, std::size_t limit);

// Scans that label their vertices instead: each face takes the colour most of its corners have
// (the first corner's when all three differ).
ToothMesh withFaceLabelsFromVertices(const ToothMesh& mesh);

// The regions, largest area first. A mesh of one colour gives one region.
std::vector<LabelRegion> splitByFaceColour(const ToothMesh& mesh);

}  // namespace opal
