#pragma once
// What the robust dentine guarantees, measured with CGAL independently of how it was built:
// (a) self-intersections, (b) crossings with the enamel and vertices outside it, (c) the
// distance to the enamel against the intended thickness t(v), (d) connectivity and orientation.
// Used by the guarantee tests and by opal-dentine-report (docs/dentine.md's table).

#include "opal/mesh/ToothMesh.h"
#include "opal/scene/Tooth.h"

#include <cstddef>

namespace opal::checks {

struct DentineChecks {
    std::size_t self_intersections = 0;   // (a): pairs of dentine faces that intersect
    bool crosses_enamel = true;           // (b)
    std::size_t enamel_crossing_faces = 0; // (b): dentine faces that intersect or touch the enamel
    std::size_t outside = 0;              // (b): dentine vertices outside the (capped) enamel
    bool enamel_has_inside = true;        // (b): its holes cap into a closed surface
    std::size_t checked_for_distance = 0; // (c): vertices where the tooth is thicker than 2t
    double within_quarter_fraction = 0.0; // (c): of those, the share within ±25% of t
    // (c): |distance - t| / t over the checked vertices, at these percentiles.
    double error_p50 = 0.0, error_p95 = 0.0, error_p99 = 0.0;
    // (d): the enamel's manifold, oriented connectivity, but for the faces left out where the
    // scan has no inside (it crosses or folds onto itself).
    bool same_connectivity = false;
    std::size_t left_out_faces = 0;
    bool outward = false;                 // (d): encloses a positive volume (holes capped)
};

// `count_self_intersections`: all pairs (slow on large meshes) rather than whether there is one.
DentineChecks checkDentine(const Tooth& tooth, const ToothMesh& dentine, bool count_self_intersections = false);

}  // namespace opal::checks
