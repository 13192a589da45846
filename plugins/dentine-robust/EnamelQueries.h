#pragma once
// The geometric questions the dentine offset asks of the enamel, answered by bounding volume
// hierarchies (opal/mesh/TriangleBvh.h) over its triangles and over the caps that close its holes.
// Built once per enamel; the queries are const and safe from several threads.

#include "opal/mesh/ToothMesh.h"

#include <glm/vec3.hpp>

#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace opal {
class PatchedTriangleBvh;
}

namespace opal::dentine {

class EnamelQueries {
public:
    // For each of the enamel's holes, the triangles (positions) of the cap over it, with corners
    // on its border: counted as walls by `room` only.
    using Caps = std::vector<std::vector<std::array<glm::dvec3, 3>>>;

    // `faces`: the part of the enamel to ask about (around an edit); empty for all of it.
    EnamelQueries(const ToothMesh& enamel, const Caps& caps, const std::vector<ToothMesh::FaceHandle>& faces = {});
    // After an edit: the hierarchy over the whole enamel as it was before (`wholeEnamel` of the
    // last build), with the faces the edit `moved` replaced, instead of one built anew.
    EnamelQueries(const ToothMesh& enamel, const Caps& caps, const PatchedTriangleBvh& whole_enamel_before,
                  const std::vector<ToothMesh::FaceHandle>& moved);
    ~EnamelQueries();
    EnamelQueries(const EnamelQueries&) = delete;
    EnamelQueries& operator=(const EnamelQueries&) = delete;

    // The distance along the unit direction from `origin` to the first wall (enamel or cap);
    // nullopt when there is none within `farthest` (a short ray that hits nothing is much cheaper
    // to follow than one to the far wall).
    // `at_cap`, if given, says whether that wall is a cap. Where no enamel lies within `farthest`,
    // a cap is looked for only within `farthest_cap` (for a caller to whom a cap farther off is
    // as good as none).
    std::optional<double> room(const glm::dvec3& origin, const glm::dvec3& direction, double farthest, bool* at_cap = nullptr,
                               double farthest_cap = std::numeric_limits<double>::infinity()) const;

    // How far along the segment from `from` to `to` it first crosses a cap, as a fraction of its
    // length; nullopt when it crosses none.
    std::optional<double> capCrossing(const glm::dvec3& from, const glm::dvec3& to) const;

    // The closest point of the enamel surface (caps excluded) to `p` if it lies nearer than
    // `radius`; nullopt when none does. One search for both questions: is anything that near,
    // and where (within `tolerance` of the closest distance: TriangleBvh::closest).
    std::optional<glm::dvec3> closestWithin(const glm::dvec3& p, double radius, double tolerance = 0.0) const;

    // The winding number of the enamel closed by its caps about `p` (1 inside, 0 outside, 2
    // where a scan overlaps itself; 0 too where its surface is turned inside out around p): the
    // signed crossings of a ray, the median of three rays where the first does not find 1 (a ray
    // through an edge counts it twice). Only for a hierarchy over the whole enamel.
    int winding(const glm::dvec3& p) const;

    // The hierarchy over the whole enamel (its triangles in face order), for the next edit; null
    // when it was built over a part of it.
    std::shared_ptr<const PatchedTriangleBvh> wholeEnamel() const;

private:
    // Whether the segment from `origin` along the unit `direction` for `length` can meet a cap.
    bool mayMeetACap(const glm::dvec3& origin, const glm::dvec3& direction, double length) const;

    struct Trees;
    std::unique_ptr<Trees> trees_;
};

}  // namespace opal::dentine
