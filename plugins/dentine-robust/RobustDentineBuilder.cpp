#include "RobustDentineBuilder.h"

#include "RobustOffset.h"

#include "opal/mesh/MeshGeometry.h"

#include <glm/geometric.hpp>

#include <QtGlobal>

#include <algorithm>
#include <chrono>
#include <limits>
#include <string>
#include <utility>

namespace opal::dentine {

namespace {
// Eq. 5 measures the height in the tooth's frame (its y axis the height axis): an edit that moves
// the ends of the tooth along its axis changes t everywhere, and the whole dentine is built anew.
std::pair<double, double> heightRange(const ToothMesh& mesh, const glm::dvec3& axis) {
    const glm::dvec3 y = glm::normalize(axis);
    double low = std::numeric_limits<double>::max(), high = std::numeric_limits<double>::lowest();
    for (const auto v : mesh.vertices()) {
        const double height = glm::dot(toGlm(mesh.point(v)), y);
        low = std::min(low, height), high = std::max(high, height);
    }
    return {low, high};
}

bool sameHeightRange(const ToothMesh& a, const ToothMesh& b, const glm::dvec3& axis) {
    return heightRange(a, axis) == heightRange(b, axis);
}


// An edit's update or, where it cannot separate its crossings (against the dentine kept around
// it, which it may not move), the whole built anew. (One result, assigned only when the update
// fails: OpenMesh's meshes have no moves, and each copy of a 48k-triangle dentine costs a
// millisecond or two.)
Result<ToothMesh> updatedOrBuiltAnew(const Tooth& tooth, const EnamelThickness& thickness, const LocalEdit& edit,
                                     RobustOffsetReport& report, OffsetState& state) {
    Result<ToothMesh> dentine = offsetDentine(tooth.enamel(), tooth.heightAxis(), thickness, {}, &report, &edit, &state);
    if (!dentine) dentine = offsetDentine(tooth.enamel(), tooth.heightAxis(), thickness, {}, &report, nullptr, &state);
    return dentine;
}
}  // namespace

Result<ToothMesh> RobustDentineBuilder::dentineOf(const Tooth& tooth, const EnamelThickness& thickness, std::uint64_t connectivity,
                                                  RobustOffsetReport& report, std::shared_ptr<const OffsetState>& kept_state) const {
    // An edit of a tooth built lately (at most a quarter of its vertices moved) is updated where
    // it reaches.
    const auto previous = recent_.find(tooth, connectivity, thickness, 0.25);
    if (previous && previous->moved.empty()) {
        kept_state = previous->state;
        return Result<ToothMesh>(std::in_place, *previous->dentine);
    }
    // What the build finds at each vertex is kept with its dentine, for the next edit.
    auto state = std::make_shared<OffsetState>();
    kept_state = state;
    // A dentine with faces left out (where the scan has no inside) is updated only with the last
    // build's state, which says which faces stay out where the edit does not reach.
    const bool faces_known = previous && (previous->dentine->n_faces() == tooth.enamel().n_faces() ||
                                          (previous->state && previous->state->left_out.size() == tooth.enamel().n_faces()));
    if (previous && faces_known && sameHeightRange(*previous->enamel, tooth.enamel(), tooth.heightAxis())) {
        const LocalEdit edit{*previous->enamel, *previous->dentine, previous->moved, previous->state.get()};
        return updatedOrBuiltAnew(tooth, thickness, edit, report, *state);
    }
    return offsetDentine(tooth.enamel(), tooth.heightAxis(), thickness, {}, &report, nullptr, state.get());
}

Result<ToothMesh> RobustDentineBuilder::doBuild(const Tooth& tooth, const EnamelThickness& thickness) const {
    const auto start = std::chrono::steady_clock::now();
    RobustOffsetReport report;
    std::shared_ptr<const OffsetState> kept_state;
    const std::uint64_t connectivity = RecentDentines::connectivityOf(tooth.enamel());
    Result<ToothMesh> dentine = dentineOf(tooth, thickness, connectivity, report, kept_state);
    if (!dentine) return dentine;
    const double offset_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (report.scan_crossings > 0)
        qWarning("%s: the scan intersects itself in %zu places%s", tooth.name().c_str(), report.scan_crossings,
                 report.inherited_crossings > 0
                     ? ("; its dentine keeps " + std::to_string(report.inherited_crossings) + " crossings").c_str()
                     : "");
    if (report.left_out_faces > 0)
        qWarning("%s: %zu dentine faces are left out where the scan crosses itself or folds flat onto itself: it has no "
                 "inside there (all enamel)%s",
                 tooth.name().c_str(), report.left_out_faces,
                 report.outside_the_solid > 0 ? ("; " + std::to_string(report.outside_the_solid) +
                                                 " of their corners lie outside the solid it bounds, where its surface is turned inside out")
                                                    .c_str()
                                              : "");
    if (report.collapsed_vertices > 0)
        qWarning("%s: %zu dentine vertices lie just under the enamel, where the repair could not separate its crossings "
                 "otherwise",
                 tooth.name().c_str(), report.collapsed_vertices);
    if (report.enamel_crossings > 0)
        qWarning("%s: %zu dentine faces cross the enamel (%s)", tooth.name().c_str(), report.enamel_crossings,
                 !report.enamel_closable   ? "an open sheet, whose holes do not close: it has no inside"
                 : report.scan_crossings > 0 ? "where the scan crosses itself, the repair could not separate them"
                                             : "the repair stopped when it no longer reduced them");
    recent_.remember(tooth, connectivity, thickness, std::make_shared<const ToothMesh>(*dentine),
                     std::move(kept_state));
    // OPAL_DENTINE_STEPS=1: the time of each step, for profiling (docs/performance.md); total:
    // the whole build, with finding the tooth among the recent ones and remembering it.
    if (qEnvironmentVariableIsSet("OPAL_DENTINE_STEPS")) {
        const auto& ms = report.ms;
        const double total = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        qInfo("%s: %zu of %zu vertices; ms: setup %.1f, reach %.1f, directions %.1f, trees %.1f, room %.1f, offsets %.1f, "
              "onto offset %.1f, untangle %.1f, repair %.1f (%d rounds); offset found after %.1f, total %.1f",
              tooth.name().c_str(), report.recomputed_vertices, tooth.enamel().n_vertices(), ms.setup, ms.reach,
              ms.directions, ms.trees, ms.room, ms.offsets, ms.onto_offset, ms.untangle, ms.repair, report.repair_rounds,
              offset_ms, total);
    }
    return dentine;
}

}  // namespace opal::dentine
