#include "EnamelQueries.h"

#include "opal/mesh/TriangleBvh.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <future>
#include <memory>

namespace opal::dentine {

namespace {
// The room and the distances are measurements, not decisions that must be consistent: plain
// doubles serve, and are several times faster per query than filtered exact predicates. (The
// crossings, which are decisions, are found with exact predicates: MeshIntersections.cpp.)
using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point toPoint(const glm::dvec3& p) { return {p.x, p.y, p.z}; }

std::optional<double> firstHit(const Tree& tree, const Kernel::Ray_3& ray) {
    const auto hit = tree.first_intersection(ray);
    if (!hit) return std::nullopt;
    if (const Point* p = boost::get<Point>(&hit->first)) return std::sqrt(CGAL::squared_distance(ray.source(), *p));
    return std::nullopt;  // a segment: the ray runs inside a face; take it as no hit
}
}  // namespace

struct EnamelQueries::Trees {
    std::vector<Triangle> surface, caps;
    Tree surface_tree, cap_tree;  // for the rays
    std::unique_ptr<TriangleBvh> distances;  // for the distances: several times faster than the AABB tree's
};

EnamelQueries::EnamelQueries(const ToothMesh& enamel, std::vector<std::array<glm::dvec3, 3>> caps,
                             const std::vector<ToothMesh::FaceHandle>& faces)
    : trees_(new Trees) {
    std::vector<TriangleBvh::Triangle> corners;
    auto add = [&](ToothMesh::FaceHandle f) {
        std::array<Point, 3> p;
        TriangleBvh::Triangle t;
        int k = 0;
        for (const auto v : enamel.fv_range(f)) {
            const auto& q = enamel.point(v);
            t[k] = glm::dvec3(q[0], q[1], q[2]);
            p[k++] = Point(q[0], q[1], q[2]);
        }
        trees_->surface.emplace_back(p[0], p[1], p[2]);
        corners.push_back(t);
    };
    if (faces.empty()) {
        trees_->surface.reserve(enamel.n_faces());
        for (const auto f : enamel.faces()) add(f);
    } else {
        trees_->surface.reserve(faces.size());
        for (const auto f : faces) add(f);
    }
    // The two structures over the same triangles, one on each core.
    std::future<std::unique_ptr<TriangleBvh>> distances =
        std::async(std::launch::async, [&corners] { return std::make_unique<TriangleBvh>(std::move(corners)); });
    trees_->surface_tree.insert(trees_->surface.begin(), trees_->surface.end());
    trees_->surface_tree.build();
    for (const auto& c : caps) trees_->caps.emplace_back(toPoint(c[0]), toPoint(c[1]), toPoint(c[2]));
    trees_->cap_tree.insert(trees_->caps.begin(), trees_->caps.end());
    trees_->cap_tree.build();
    trees_->distances = distances.get();
}

EnamelQueries::~EnamelQueries() = default;

std::optional<double> EnamelQueries::room(const glm::dvec3& origin, const glm::dvec3& direction, double farthest) const {
    const Kernel::Segment_3 segment(toPoint(origin), toPoint(origin + farthest * direction));
    if (!trees_->surface_tree.do_intersect(segment) && (trees_->caps.empty() || !trees_->cap_tree.do_intersect(segment)))
        return std::nullopt;
    const Kernel::Ray_3 ray(toPoint(origin), Kernel::Vector_3(direction.x, direction.y, direction.z));
    std::optional<double> hit = firstHit(trees_->surface_tree, ray);
    if (!trees_->caps.empty()) {
        const std::optional<double> cap_hit = firstHit(trees_->cap_tree, ray);
        if (cap_hit && (!hit || *cap_hit < *hit)) hit = cap_hit;
    }
    return hit;
}

std::optional<double> EnamelQueries::capCrossing(const glm::dvec3& from, const glm::dvec3& to) const {
    const double length = glm::length(to - from);
    if (trees_->caps.empty() || length <= 0.0) return std::nullopt;
    const Kernel::Segment_3 segment(toPoint(from), toPoint(to));
    if (!trees_->cap_tree.do_intersect(segment)) return std::nullopt;
    const glm::dvec3 direction = (to - from) / length;
    const std::optional<double> hit =
        firstHit(trees_->cap_tree, Kernel::Ray_3(toPoint(from), Kernel::Vector_3(direction.x, direction.y, direction.z)));
    if (!hit) return 0.0;  // along a cap's plane: crossing from the start
    return std::min(1.0, *hit / length);
}

std::optional<glm::dvec3> EnamelQueries::closestWithin(const glm::dvec3& p, double radius) const {
    const TriangleBvh::Closest found = trees_->distances->closest(p, radius * radius);
    if (found.triangle < 0) return std::nullopt;
    return found.point;
}

}  // namespace opal::dentine
