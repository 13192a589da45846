#include "EnamelQueries.h"

#include "opal/mesh/PatchedTriangleBvh.h"
#include "opal/mesh/TriangleBvh.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace opal::dentine {

// The room and the distances are measurements, not decisions that must be consistent: plain
// doubles serve. (The crossings, which are decisions, are found with CGAL's exact predicates:
// MeshIntersections.cpp.)
struct EnamelQueries::Trees {
    std::shared_ptr<const PatchedTriangleBvh> surface;
    std::unique_ptr<TriangleBvh> caps;
    // Each cap lies between two planes across the mean of its triangles' normals (a cervical cap
    // is nearly flat, however the scan is turned): a segment that stays to one side of them all
    // meets no cap, which a few products tell. The hierarchy over the caps' long, thin triangles
    // (a cap's border is a crown's whole margin) is a poor fit for a ray: each of the U3 crown's
    // rooms looked at 34 of them, and the caps took most of the room's time.
    struct Slab {
        glm::dvec3 normal{0.0};  // zero: a cap with no mean normal (every segment is asked)
        double low = 0.0, high = 0.0;
    };
    std::vector<Slab> cap_slabs;
    bool whole = false;  // the surface's hierarchy covers all of the enamel, in face order

    // The caps' hierarchy, over all their triangles, and each cap's slab (padded by a millionth of
    // the cap's size, far beyond the rounding of the heights and of a ray's test).
    void setCaps(const Caps& by_hole) {
        std::vector<TriangleBvh::Triangle> all;
        for (const auto& cap : by_hole) {
            if (cap.empty()) continue;
            glm::dvec3 normal(0.0);
            for (const auto& t : cap) normal += glm::cross(t[1] - t[0], t[2] - t[0]), all.push_back(t);
            const double length = glm::length(normal);
            Slab slab;
            slab.normal = length > 0.0 ? normal / length : glm::dvec3(0.0);
            double low = std::numeric_limits<double>::infinity(), high = -low, size = 0.0;
            for (const auto& t : cap)
                for (const auto& corner : t) {
                    const double height = glm::dot(slab.normal, corner);
                    low = std::min(low, height), high = std::max(high, height);
                    size = std::max(size, glm::length(corner - cap.front()[0]));
                }
            const double pad = 1e-6 * size + 1e-9 * (std::abs(low) + std::abs(high));
            slab.low = low - pad, slab.high = high + pad;
            cap_slabs.push_back(slab);
        }
        caps = std::make_unique<TriangleBvh>(std::move(all));
    }
};

namespace {
TriangleBvh::Triangle triangleOf(const ToothMesh& enamel, ToothMesh::FaceHandle f) {
    TriangleBvh::Triangle t;
    int k = 0;
    for (const auto v : enamel.fv_range(f)) {
        const auto& q = enamel.point(v);
        t[k++] = glm::dvec3(q[0], q[1], q[2]);
    }
    return t;
}
}  // namespace

EnamelQueries::EnamelQueries(const ToothMesh& enamel, const Caps& caps, const std::vector<ToothMesh::FaceHandle>& faces)
    : trees_(new Trees) {
    std::vector<TriangleBvh::Triangle> surface;
    if (faces.empty()) {
        surface.reserve(enamel.n_faces());
        for (const auto f : enamel.faces()) surface.push_back(triangleOf(enamel, f));
    } else {
        surface.reserve(faces.size());
        for (const auto f : faces) surface.push_back(triangleOf(enamel, f));
    }
    trees_->whole = faces.empty();
    // (TriangleBvh builds a large hierarchy's two halves on two cores; the caps' is small.)
    trees_->surface = std::make_shared<const PatchedTriangleBvh>(std::move(surface));
    trees_->setCaps(caps);
}

EnamelQueries::EnamelQueries(const ToothMesh& enamel, const Caps& caps, const PatchedTriangleBvh& whole_enamel_before,
                             const std::vector<ToothMesh::FaceHandle>& moved)
    : trees_(new Trees) {
    std::vector<std::pair<int, TriangleBvh::Triangle>> moved_triangles;
    moved_triangles.reserve(moved.size());
    for (const auto f : moved) moved_triangles.emplace_back(f.idx(), triangleOf(enamel, f));
    trees_->surface = std::make_shared<const PatchedTriangleBvh>(whole_enamel_before.replaced(moved_triangles));
    trees_->whole = true;
    trees_->setCaps(caps);
}

bool EnamelQueries::mayMeetACap(const glm::dvec3& origin, const glm::dvec3& direction, double length) const {
    for (const Trees::Slab& slab : trees_->cap_slabs) {
        if (slab.normal == glm::dvec3(0.0)) return true;
        const double from = glm::dot(slab.normal, origin), rate = glm::dot(slab.normal, direction);
        // The heights the segment spans (a segment without end, a ray, goes on the way it rises).
        double low = from, high = from;
        if (rate != 0.0) (rate > 0.0 ? high : low) = std::isinf(length) ? std::copysign(length, rate) : from + rate * length;
        if (high >= slab.low && low <= slab.high) return true;
    }
    return false;
}

std::shared_ptr<const PatchedTriangleBvh> EnamelQueries::wholeEnamel() const {
    return trees_->whole ? trees_->surface : nullptr;
}

EnamelQueries::~EnamelQueries() = default;

std::optional<double> EnamelQueries::room(const glm::dvec3& origin, const glm::dvec3& direction, double farthest, bool* at_cap,
                                          double farthest_cap) const {
    std::optional<double> hit = trees_->surface->firstHit(origin, direction, farthest);
    const double reach = hit ? *hit : std::min(farthest, farthest_cap);
    const std::optional<double> cap_hit =
        mayMeetACap(origin, direction, reach) ? trees_->caps->firstHit(origin, direction, reach) : std::nullopt;
    if (cap_hit) hit = cap_hit;
    if (at_cap) *at_cap = cap_hit.has_value();
    return hit;
}

std::optional<double> EnamelQueries::capCrossing(const glm::dvec3& from, const glm::dvec3& to) const {
    const double length = glm::length(to - from);
    if (length <= 0.0) return std::nullopt;
    const glm::dvec3 direction = (to - from) / length;
    if (!mayMeetACap(from, direction, length)) return std::nullopt;
    const std::optional<double> hit = trees_->caps->firstHit(from, direction, length);
    if (!hit) return std::nullopt;
    return std::min(1.0, *hit / length);
}

int EnamelQueries::winding(const glm::dvec3& p) const {
    // Directions unrelated to the axes and to one another, so that a ray seldom runs along an
    // edge or a face of a scan aligned with its axes.
    static const glm::dvec3 directions[3] = {glm::normalize(glm::dvec3(0.5377, 0.8163, 0.2108)),
                                             glm::normalize(glm::dvec3(-0.7071, 0.3162, -0.6325)),
                                             glm::normalize(glm::dvec3(0.3119, -0.5923, 0.7428))};
    auto along = [&](const glm::dvec3& d) { return trees_->surface->signedCrossings(p, d) + trees_->caps->signedCrossings(p, d); };
    const int first = along(directions[0]);
    if (first == 1) return first;
    int found[3] = {first, along(directions[1]), along(directions[2])};
    std::sort(found, found + 3);
    return found[1];
}

std::optional<glm::dvec3> EnamelQueries::closestWithin(const glm::dvec3& p, double radius, double tolerance) const {
    const TriangleBvh::Closest found = trees_->surface->closest(p, radius * radius, tolerance);
    if (found.triangle < 0) return std::nullopt;
    return found.point;
}

}  // namespace opal::dentine
