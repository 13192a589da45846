#include "opal/mesh/PatchedTriangleBvh.h"

namespace opal {

PatchedTriangleBvh::PatchedTriangleBvh(std::vector<Triangle> triangles)
    : built_(std::make_shared<const TriangleBvh>(std::move(triangles))) {}

PatchedTriangleBvh PatchedTriangleBvh::replaced(const std::vector<std::pair<int, Triangle>>& replacements) const {
    const std::size_t n = built_->size();
    // The triangles replaced before and now, each with its newest corners.
    std::vector<int> latest(n, -1);  // per triangle: its place in `corners`
    std::vector<int> indices;
    std::vector<Triangle> corners;
    auto put = [&](int index, const Triangle& triangle) {
        if (latest[std::size_t(index)] < 0) {
            latest[std::size_t(index)] = int(indices.size());
            indices.push_back(index), corners.push_back(triangle);
        } else {
            corners[std::size_t(latest[std::size_t(index)])] = triangle;
        }
    };
    for (std::size_t k = 0; k < patch_indices_.size(); ++k) put(patch_indices_[k], patch_->triangle(int(k)));
    for (const auto& [index, triangle] : replacements)
        if (index >= 0 && std::size_t(index) < n) put(index, triangle);
    if (indices.size() > n / 4) {
        // Built anew over all of them as they are now.
        std::vector<Triangle> all(n);
        for (std::size_t i = 0; i < n; ++i) all[i] = latest[i] < 0 ? built_->triangle(int(i)) : corners[std::size_t(latest[i])];
        return PatchedTriangleBvh(std::move(all));
    }
    PatchedTriangleBvh patched;
    patched.built_ = built_;
    auto is_replaced = std::make_shared<std::vector<char>>(n, 0);
    for (const int index : indices) (*is_replaced)[std::size_t(index)] = 1;
    patched.is_replaced_ = std::move(is_replaced);
    patched.patch_ = std::make_shared<const TriangleBvh>(std::move(corners));
    patched.patch_indices_ = std::move(indices);
    return patched;
}

TriangleBvh::Closest PatchedTriangleBvh::closest(const glm::dvec3& p, double bound2, double tolerance) const {
    if (!is_replaced_) return built_->closest(p, bound2, tolerance);
    // (With a tolerance: nothing kept lies nearer than its share of the kept point's distance, nor
    // anything of the patch nearer than its share of the patched point's, which is nearer.)
    const TriangleBvh::Closest kept = built_->closest(p, bound2, *is_replaced_, tolerance);
    TriangleBvh::Closest patched = patch_->closest(p, kept.squared_distance, tolerance);
    if (patched.triangle < 0) return kept;
    patched.triangle = patch_indices_[std::size_t(patched.triangle)];
    return patched;
}

std::optional<double> PatchedTriangleBvh::firstHit(const glm::dvec3& origin, const glm::dvec3& direction, double farthest) const {
    if (!is_replaced_) return built_->firstHit(origin, direction, farthest);
    const std::optional<double> kept = built_->firstHit(origin, direction, farthest, *is_replaced_);
    const std::optional<double> patched = patch_->firstHit(origin, direction, kept ? *kept : farthest);
    return patched ? patched : kept;
}

int PatchedTriangleBvh::signedCrossings(const glm::dvec3& origin, const glm::dvec3& direction) const {
    if (!is_replaced_) return built_->signedCrossings(origin, direction);
    return built_->signedCrossings(origin, direction, *is_replaced_) + patch_->signedCrossings(origin, direction);
}

}  // namespace opal
