#pragma once
// The enamel-to-dentine map for a dentine that is not the image of the enamel (a surface
// segmented from a CT scan, as section 1.1 of the paper suggests): each enamel vertex maps to the
// nearest dentine vertex. A uniform grid over the dentine keeps it near linear in the vertex
// counts.

#include "opal/mesh/ToothMesh.h"

#include <glm/vec3.hpp>

#include <vector>

namespace opal::layers {

std::vector<glm::vec3> nearestDentinePositions(const ToothMesh& enamel, const ToothMesh& dentine);

}  // namespace opal::layers
