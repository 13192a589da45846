#pragma once
// Regions painted by hand onto a merged scan that came without labels (a stone model, an
// unsegmented intraoral scan): the technician paints each tooth in a label colour of its own,
// and Split by label colours (LabelRegions.h) then makes one surface per tooth, the largest
// region being the gingiva. A dab paints the faces around the hit face that lie within the
// brush's reach, spreading across edges only, so it does not jump a gap to the neighbouring tooth.

#include "opal/mesh/ToothMesh.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <vector>

namespace opal {

// The colours the painter offers: index 0 for the gingiva, then one per tooth, each far from the
// others and from the gingiva's.
const std::vector<OpenMesh::Vec4uc>& labelPalette();

struct LabelDab {
    glm::dvec3 centre{0.0};
    int face = -1;            // the face the pointer hit (the spread starts there)
    double radius_mm = 1.0;   // faces with a corner within this distance of the centre
    OpenMesh::Vec4uc colour{255, 255, 255, 255};
};

// The mesh with the dab's faces in its colour; `painted` counts the faces that changed. Faces
// that carry no label yet (`labelled` false: a scan's first dab) all start as the gingiva's.
ToothMesh paintedLabel(const ToothMesh& mesh, const LabelDab& dab, bool labelled, std::size_t* painted = nullptr);

}  // namespace opal
