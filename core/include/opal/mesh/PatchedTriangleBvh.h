#pragma once
// A hierarchy over triangles some of which were replaced since it was built (an edit moved
// them): the hierarchy built then, shared and left as it was, answers for the triangles it kept,
// and one over the replaced triangles as they are now answers for those. Replacing a few percent
// of a scan's triangles builds a hierarchy over those alone, in a fraction of the time that
// copying and refitting the whole took (under a millisecond against 6 ms on a 48k-triangle
// crown); once more than a quarter of them are replaced, the whole is built anew. Queries are
// those of TriangleBvh, with the same answers as a hierarchy built over the triangles as they are.

#include "opal/mesh/TriangleBvh.h"

#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace opal {

class PatchedTriangleBvh {
public:
    using Triangle = TriangleBvh::Triangle;

    explicit PatchedTriangleBvh(std::vector<Triangle> triangles);

    // This hierarchy with the triangles of `replacements` (indices into the triangles given,
    // with their new corners) replaced; this one is left as it was.
    PatchedTriangleBvh replaced(const std::vector<std::pair<int, Triangle>>& replacements) const;

    TriangleBvh::Closest closest(const glm::dvec3& p, double bound2 = std::numeric_limits<double>::infinity(), double tolerance = 0.0) const;
    std::optional<double> firstHit(const glm::dvec3& origin, const glm::dvec3& direction,
                                   double farthest = std::numeric_limits<double>::infinity()) const;
    int signedCrossings(const glm::dvec3& origin, const glm::dvec3& direction) const;

    std::size_t size() const { return built_->size(); }
    // How many of the triangles are answered for by the hierarchy over the replaced ones.
    std::size_t replacedCount() const { return patch_indices_.size(); }

private:
    PatchedTriangleBvh() = default;

    std::shared_ptr<const TriangleBvh> built_;  // over the triangles as they were when it was built
    // Per triangle, whether it was replaced since (null: none was); the replaced ones as they are
    // now, in a hierarchy of their own, with their indices among the triangles given.
    std::shared_ptr<const std::vector<char>> is_replaced_;
    std::shared_ptr<const TriangleBvh> patch_;
    std::vector<int> patch_indices_;
};

}  // namespace opal
