#include "opal/layers/DentineScaling.h"

#include "opal/mesh/MeshGeometry.h"

#include <algorithm>

namespace opal::layers {

ToothMesh scaleToDentine(const ToothMesh& enamel, const ToothFrame& frame, const EnamelThickness& range) {
    ToothMesh dentine = enamel;
    const glm::dvec3 l = frame.extent();
    for (const auto v : dentine.vertices()) {
        const glm::dvec3 position = toGlm(enamel.point(v));
        const double t = enamelThicknessAt(frame, range, position);
        const glm::dvec3 q = frame.toFrame(position);
        glm::dvec3 moved = q;
        // Eq. 6-7: across the height axis, about the barycentre; a layer thicker than half the
        // tooth leaves no dentine there (scale 0), never an inverted one.
        const double s_x = l.x > 0.0 ? std::max(0.0, (l.x - 2.0 * t) / l.x) : 0.0;
        const double s_z = l.z > 0.0 ? std::max(0.0, (l.z - 2.0 * t) / l.z) : 0.0;
        moved.x = s_x * (q.x - frame.barycentre.x) + frame.barycentre.x;
        moved.z = s_z * (q.z - frame.barycentre.z) + frame.barycentre.z;
        // Eq. 8: along the height axis from the cervical end, so both meshes meet there.
        moved.y = frame.min.y + (q.y - frame.min.y) * std::max(0.0, (l.y - t) / l.y);
        const glm::dvec3 p = frame.fromFrame(moved);
        dentine.set_point(v, OpenMesh::Vec3f(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)));
    }
    recomputeNormals(dentine);
    return dentine;
}

}  // namespace opal::layers
