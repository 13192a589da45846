#pragma once
// The paper's dentine (equations 6-8): a copy of the enamel surface, scaled in the plane across
// the height axis about the barycentre by (l - 2t) / l, and along the height axis by
// (l_y - t) / l_y from the cervical end of the bounding box, so that the two surfaces meet there.
// t is each vertex's enamel thickness (eq. 5). The copy keeps the enamel's connectivity: vertex
// i of the dentine is the image of vertex i of the enamel, which is the enamel-to-dentine map
// that the first render pass writes.
//
// As the paper says, this is not robust where the tooth is concave: the scaled surface can cross
// the enamel or itself. The robust builder is a separate plugin.

#include "opal/layers/EnamelThickness.h"

namespace opal::layers {

ToothMesh scaleToDentine(const ToothMesh& enamel, const ToothFrame& frame, const EnamelThickness& range);

}  // namespace opal::layers
