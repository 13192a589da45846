#pragma once
// The robust dentine: the enamel surface offset inward, vertex for vertex, by the enamel
// thickness t(v) of eq. 5, limited where the tooth is too thin for it and repaired where the
// offset folds. Unlike the paper's scaling towards the barycentre it follows the tooth's own
// shape, so deep fissures, lingual hollows and merged arches keep their dentine inside.
//
// 1. Each vertex's room: a ray from the vertex along its inward normal, cast against the enamel
//    closed by caps over its holes (a crown shell is closed at its margin), gives the distance h
//    to the opposite wall.
// 2. The offset o = min(t, κ·h) with κ = 0.4: where the tooth is thicker than 2.5 t the dentine
//    lies at t; where it is thinner the dentine thins out with it (its own thickness is
//    (1 - 2κ) h), which gives the paper's all-enamel edges (§2.4).
// 3. The thinned offsets are smoothed over the surface (never above κ·h), so that the dentine
//    does not copy the noise of the scan's thickness.
// 4. Repair: where the offset surface intersects itself (inward normals converge over cusps
//    sharper than t), the offsets of the faces involved and their neighbours are shrunk, and
//    after a few rounds the region is also smoothed (scans that fold themselves, which an offset
//    copies), until CGAL finds no self-intersection.
// Vertices of a margin (boundary) move in the margin's plane, perpendicular to the height axis,
// so that the dentine's margin stays aligned with the enamel's.

#include "opal/mesh/ToothMesh.h"
#include "opal/scene/Tooth.h"
#include "opal/util/Result.h"

namespace opal::dentine {

struct RobustOffsetReport {
    int repair_rounds = 0;             // rounds of self-intersection repair that were needed
    std::size_t repaired_vertices = 0;  // vertices whose offset the repair shrank
    std::size_t thinned_vertices = 0;   // vertices with o < t (too little room for t)
    // A scan that crosses itself: its own crossing pairs, and those its dentine keeps where
    // the repair could not separate them.
    std::size_t scan_crossings = 0;
    std::size_t inherited_crossings = 0;
};

struct RobustOffsetOptions {
    double room_fraction = 0.4;  // κ
    int smoothing_rounds = 4;
    int max_repair_rounds = 40;
};

// Fails if the repair cannot remove every self-intersection of the offset of a scan that does
// not intersect itself; for one that does, the crossings left are reported instead.
Result<ToothMesh> offsetDentine(const ToothMesh& enamel, const glm::dvec3& height_axis, const EnamelThickness& thickness,
                                const RobustOffsetOptions& options = {}, RobustOffsetReport* report = nullptr);

}  // namespace opal::dentine
