#pragma once
// A bounding volume hierarchy over triangles for the questions the dentine offset asks tens of
// thousands of times a build: which point of the triangles is closest to a point, if any lies
// within a given distance, and where a ray first meets them. Measurements, in plain doubles but
// for the boxes the closest-point search measures four at a time in floats, rounded outwards (the
// decisions about crossings are CGAL's, with exact predicates).
//
// Each node splits its triangles along the longest axis of their centroids where the surface area
// heuristic over sixteen bins puts the split (at the median where the centroids fall in one bin);
// the root's two subtrees are built on two cores. Leaves hold up to four triangles; the nodes lie
// in one array in depth-first order. A search takes the nearer child first and skips a subtree as
// soon as its box (or, for the closest point, the slab between two planes around its triangles)
// lies beyond the best distance so far, and a triangle as soon as its plane does, before its
// closest point is sought. Read-only once built: queries are safe from several threads.

#include "opal/util/UnfilledVector.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace opal {

class TriangleBvh {
public:
    using Triangle = std::array<glm::dvec3, 3>;

    explicit TriangleBvh(std::vector<Triangle> triangles);

    struct Closest {
        glm::dvec3 point{0.0};
        double squared_distance = std::numeric_limits<double>::infinity();
        int triangle = -1;  // index into the triangles given; -1: none within the bound
    };

    // The closest point of the triangles to `p` among those nearer than sqrt(bound2). The tighter
    // the bound, the faster: with none within it, the search ends where the sphere leaves the
    // boxes.
    //
    // With a `tolerance`, a point of the triangles within that fraction of the closest distance:
    // none lies nearer than (1 - tolerance) times the distance of the point found (whether any
    // lies within the bound is answered exactly all the same). Where many triangles lie at nearly
    // the same distance (a point at the bottom of a furrow, with walls all round), the exact search
    // measures them all; one that may stop a percent short of the closest measures a few.
    Closest closest(const glm::dvec3& p, double bound2 = std::numeric_limits<double>::infinity(), double tolerance = 0.0) const;

    // How far along the ray from `origin` in the unit `direction` it first meets a triangle, if
    // within `farthest` (Möller-Trumbore; a ray along a triangle's plane does not meet it).
    std::optional<double> firstHit(const glm::dvec3& origin, const glm::dvec3& direction,
                                   double farthest = std::numeric_limits<double>::infinity()) const;

    // The same, with the triangle it meets (its index among those given).
    struct Hit {
        double distance = 0.0;
        int triangle = -1;
    };
    std::optional<Hit> firstHitTriangle(const glm::dvec3& origin, const glm::dvec3& direction,
                                        double farthest = std::numeric_limits<double>::infinity()) const;
    // The ray's signed crossings beyond `origin`: +1 for each triangle it leaves through the front
    // of (its corners counter-clockwise seen from outside), -1 for each it enters through. Of a
    // closed surface, the winding number about `origin`: 1 inside, 0 outside, 2 where the surface
    // overlaps itself (a ray through an edge or a corner may count it twice).
    int signedCrossings(const glm::dvec3& origin, const glm::dvec3& direction) const;

    // The same questions of all the triangles but those flagged in `skipped` (a flag for each
    // triangle given): of a hierarchy whose triangles an edit replaced, the ones it kept, without
    // building it again (the replaced ones are another's: opal/mesh/PatchedTriangleBvh.h).
    Closest closest(const glm::dvec3& p, double bound2, const std::vector<char>& skipped, double tolerance = 0.0) const;
    std::optional<double> firstHit(const glm::dvec3& origin, const glm::dvec3& direction, double farthest,
                                   const std::vector<char>& skipped) const;
    int signedCrossings(const glm::dvec3& origin, const glm::dvec3& direction, const std::vector<char>& skipped) const;

    std::size_t size() const { return triangles_.size(); }

    // The corners of triangle `index` (of those given).
    const Triangle& triangle(int index) const { return triangles_[slot_[std::size_t(index)]].corners; }

private:
    struct Node {
        glm::dvec3 min, max;
        std::uint32_t first;  // a leaf's first triangle, or an inner node's second child
        std::uint32_t count;  // triangles of a leaf; 0 for an inner node (its first child follows it)
    };
    struct Item {
        Triangle corners;
        // The unit normal of its plane (zero for a degenerate triangle): the distance to the
        // plane bounds the distance to the triangle from below, and rules most out at once.
        glm::dvec3 normal;
        int original;
    };
    static Item item(const Triangle& corners, int original);

    // The same hierarchy with four children to a node, for the closest-point search and a ray's
    // first hit (most of the dentine's time): each of its nodes takes a binary node's children
    // and, where one is an inner node, that node's children in its place, the largest first. The
    // four boxes, in floats rounded outwards, are measured side by side in one vector register;
    // a search visits about half as many nodes as in the binary tree. The signed crossings,
    // asked far less often, walk the binary tree.
    //
    // Each slot also bounds its triangles between two parallel planes across their mean normal
    // (a slab). Near a scan's surface a box is a poor fit: a patch of it tilted across the axes
    // fills its box, and a point at some distance above it lies within the distance of the box
    // long before it does of the patch; the slab of a gently curved patch is thin whatever its
    // tilt. The closest-point search takes the larger of the two distances, and from a point
    // hovering at a dentine's depth over the enamel rules most subtrees out several levels higher
    // up: it answers whether any enamel lies within 0.81 mm of a point 1 mm inside the U3 crown
    // 2.2 times as fast. (Rays do not look at the slabs: one cast from just inside the surface
    // lies within the slabs around its own vertex, and clipping it by the others cost more than
    // it saved.) A slot whose triangles face every way has no slab (a zero normal between
    // infinite planes).
    struct alignas(16) WideNode {
        float min_x[4], min_y[4], min_z[4], max_x[4], max_y[4], max_z[4];
        float normal_x[4], normal_y[4], normal_z[4], plane_low[4], plane_high[4];
        std::uint32_t child[4];   // an inner child's wide node, or a leaf's first triangle
        std::uint32_t count[4];   // a leaf's triangles; 0 for an inner child or an empty slot
        std::uint32_t source[4];  // the binary node in each slot (kEmptySlot if none)
    };
    static constexpr std::uint32_t kEmptySlot = 0xffffffffu;
    std::uint32_t buildWide(std::uint32_t binary);
    // The wide nodes' boxes and slabs, from the binary nodes' boxes and the triangles.
    void fitWideBoxes();

    struct Builder;
    template <class Skip>
    Closest closest(const glm::dvec3& p, double bound2, double tolerance, const Skip& skip) const;
    template <class Skip>
    std::optional<double> firstHit(const glm::dvec3& origin, const glm::dvec3& direction, double farthest, const Skip& skip,
                                   int* hit_triangle = nullptr) const;
    template <class Skip>
    int signedCrossings(const glm::dvec3& origin, const glm::dvec3& direction, const Skip& skip) const;

    UnfilledVector<Item> triangles_;
    std::vector<Node> nodes_;
    std::vector<WideNode> wide_;
    float query_padding_ = 0.0f;  // of the wide boxes, for the rounding of a query point to floats
    UnfilledVector<std::uint32_t> slot_;  // where each triangle given lies in triangles_
};

// The point of triangle abc closest to p (Ericson, Real-Time Collision Detection, 5.1.5).
glm::dvec3 closestPointOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

}  // namespace opal
