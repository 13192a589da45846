#pragma once
// A scan's size against what teeth and arches measure, to catch a file in another unit.
// Scanners export millimetres, but a file that passed through other tools may be in metres,
// inches, or ten times too large; rendered as millimetres its enamel and its scattering would be
// physically wrong by that factor, with nothing to show it.
//
// What is plausible (millimetres):
//  - a single tooth is at most 20 mm across its crown (its second-largest extent: the longest
//    one may be a root, up to 40 mm tip to tip);
//  - an arch or a cast (two large extents over a small one, or three or more teeth) is at most
//    100 mm across;
//  - nothing a scan shows is under 2 mm.

#include "opal/scene/Tooth.h"

#include <string>
#include <vector>

namespace opal {

struct ScanSize {
    bool arch = false;           // taken for an arch or a cast rather than a single tooth
    double extent_mm = 0.0;      // the extent the verdict is about (see above)
    bool plausible = true;
    double suggested_scale = 1.0;  // what would make it plausible: 0.1, 0.001, 25.4, ...
    std::string problem;           // empty where plausible: "87.2 mm across, ..." (no file name)
};

// The verdict on the teeth one file gave.
ScanSize checkScanSize(const std::vector<const ToothMesh*>& surfaces);

// Every point multiplied by `scale` about the origin (so that files in one coordinate frame stay
// in it).
ToothMesh scaledMesh(const ToothMesh& mesh, double scale);

}  // namespace opal
