#pragma once
// Equation 5: the enamel thickness at a vertex grows linearly along the height axis, from t_min
// at the cervical end of the bounding box to t_max at the occlusal or incisal end:
//   t = t_min + (t_max - t_min) (v_y - y_min) / l_y.
// The paper's "reference direction per jaw" is the height axis, which points to the crown in
// both jaws (upper teeth have it pointing down).

#include "opal/layers/ToothFrame.h"
#include "opal/scene/Tooth.h"

#include <vector>

namespace opal::layers {

// The ranges Opal starts from, by tooth type (mm). The paper leaves them to the user; these
// follow the anatomy: enamel is thickest over molar cusps (about 2-2.5 mm) and incisal edges
// (about 1 mm), and thins out towards the cemento-enamel junction.
EnamelThickness defaultEnamelThickness(ToothType type);

double enamelThicknessAt(const ToothFrame& frame, const EnamelThickness& range, const glm::dvec3& position);

// Per vertex of the mesh, in vertex order.
std::vector<double> enamelThickness(const ToothMesh& mesh, const ToothFrame& frame, const EnamelThickness& range);
// The same from the height axis alone: eq. 5 reads only the heights along it (the frame's y),
// which spares finding the rest of the frame (its horizontal axes and barycentre).
std::vector<double> enamelThickness(const ToothMesh& mesh, const glm::dvec3& height_axis, const EnamelThickness& range);

}  // namespace opal::layers
