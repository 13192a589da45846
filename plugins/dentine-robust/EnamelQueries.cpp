#include "EnamelQueries.h"

#include "opal/mesh/TriangleBvh.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <future>
#include <memory>

namespace opal::dentine {

// The room and the distances are measurements, not decisions that must be consistent: plain
// doubles serve. (The crossings, which are decisions, are found with CGAL's exact predicates:
// MeshIntersections.cpp.)
struct EnamelQueries::Trees {
    std::unique_ptr<TriangleBvh> surface, caps;
};

EnamelQueries::EnamelQueries(const ToothMesh& enamel, std::vector<std::array<glm::dvec3, 3>> caps,
                             const std::vector<ToothMesh::FaceHandle>& faces)
    : trees_(new Trees) {
    std::vector<TriangleBvh::Triangle> surface;
    auto add = [&](ToothMesh::FaceHandle f) {
        TriangleBvh::Triangle t;
        int k = 0;
        for (const auto v : enamel.fv_range(f)) {
            const auto& q = enamel.point(v);
            t[k++] = glm::dvec3(q[0], q[1], q[2]);
        }
        surface.push_back(t);
    };
    if (faces.empty()) {
        surface.reserve(enamel.n_faces());
        for (const auto f : enamel.faces()) add(f);
    } else {
        surface.reserve(faces.size());
        for (const auto f : faces) add(f);
    }
    // The two hierarchies side by side, one on each core.
    std::future<std::unique_ptr<TriangleBvh>> cap_tree =
        std::async(std::launch::async, [&caps] { return std::make_unique<TriangleBvh>(std::move(caps)); });
    trees_->surface = std::make_unique<TriangleBvh>(std::move(surface));
    trees_->caps = cap_tree.get();
}

EnamelQueries::~EnamelQueries() = default;

std::optional<double> EnamelQueries::room(const glm::dvec3& origin, const glm::dvec3& direction, double farthest) const {
    std::optional<double> hit = trees_->surface->firstHit(origin, direction, farthest);
    if (const std::optional<double> cap_hit = trees_->caps->firstHit(origin, direction, hit ? *hit : farthest)) hit = cap_hit;
    return hit;
}

std::optional<double> EnamelQueries::capCrossing(const glm::dvec3& from, const glm::dvec3& to) const {
    const double length = glm::length(to - from);
    if (length <= 0.0) return std::nullopt;
    const std::optional<double> hit = trees_->caps->firstHit(from, (to - from) / length, length);
    if (!hit) return std::nullopt;
    return std::min(1.0, *hit / length);
}

std::optional<glm::dvec3> EnamelQueries::closestWithin(const glm::dvec3& p, double radius) const {
    const TriangleBvh::Closest found = trees_->surface->closest(p, radius * radius);
    if (found.triangle < 0) return std::nullopt;
    return found.point;
}

}  // namespace opal::dentine
