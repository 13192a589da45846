#pragma once
// A tooth's type and jaw from its shape, for scans named by patient, date or order number rather
// than by tooth (ToothKind.h's guess from the file name is only a hint). What tells them apart,
// in millimetres (Ash & Nelson's tables of crown dimensions):
//  - an incisor ends in a blade: across its last 1.2 mm it is over twice as wide as thick;
//  - a molar is the widest crown (10-11.5 mm across, incisors 5-9, premolars and canines 7-8);
//  - a canine ends in one point, a premolar in two cusps across its width;
//  - an upper central incisor is 8.5 mm wide, a lower one 5-6.

#include "opal/mesh/ToothMesh.h"
#include "opal/scene/ToothKind.h"

#include <glm/vec3.hpp>

#include <optional>
#include <string>

namespace opal {

struct ToothShape {
    double height_mm = 0.0;       // along the height axis
    double width_mm = 0.0;        // the widest across it
    double depth_mm = 0.0;        // across it, at right angles to the width
    // The same two over the last 1.2 mm of each end along the axis (which may point either way).
    struct End {
        double width_mm = 0.0, depth_mm = 0.0;
        // How thin it is for its width: under about 0.45 a blade (an incisal edge), near 1 round
        // (a cusp's tip, a root's apex).
        double flatness() const { return width_mm > 0.0 ? depth_mm / width_mm : 1.0; }
    };
    End top_end, bottom_end;
};

// Measured along `height_axis` (from the cervical end to the crown's end), in the scan's units
// times `scale` (to measure a scan in another unit as it would be in millimetres).
ToothShape measureToothShape(const ToothMesh& mesh, const glm::dvec3& height_axis, double scale = 1.0);

struct InferredKind {
    ToothType type = ToothType::Molar;
    std::optional<Jaw> jaw;  // where the shape tells it
    std::string reason;      // "a blade 8.2 mm wide, 1.9 mm thick at its end"
};

InferredKind inferToothKind(const ToothShape& shape);

}  // namespace opal
