#include "EnamelQueries.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>

#include <cmath>

namespace opal::dentine {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using SurfacePrimitive = CGAL::AABB_face_graph_triangle_primitive<ToothMesh>;
using SurfaceTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, SurfacePrimitive>>;
using CapPrimitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
using CapTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CapPrimitive>>;

Point toPoint(const glm::dvec3& p) { return {p.x, p.y, p.z}; }

template <class Tree>
std::optional<double> firstHit(const Tree& tree, const Kernel::Ray_3& ray) {
    const auto hit = tree.first_intersection(ray);
    if (!hit) return std::nullopt;
    if (const Point* p = boost::get<Point>(&hit->first)) return std::sqrt(CGAL::squared_distance(ray.source(), *p));
    return std::nullopt;  // a segment: the ray runs inside a face; take it as no hit
}
}  // namespace

struct EnamelQueries::Trees {
    SurfaceTree surface;
    std::vector<Triangle> caps;
    CapTree cap_tree;
};

EnamelQueries::EnamelQueries(const ToothMesh& enamel, std::vector<std::array<glm::dvec3, 3>> caps) : trees_(new Trees) {
    trees_->surface.insert(faces(enamel).first, faces(enamel).second, enamel);
    trees_->surface.build();
    trees_->surface.accelerate_distance_queries();
    for (const auto& c : caps) trees_->caps.emplace_back(toPoint(c[0]), toPoint(c[1]), toPoint(c[2]));
    trees_->cap_tree.insert(trees_->caps.begin(), trees_->caps.end());
    trees_->cap_tree.build();
}

EnamelQueries::~EnamelQueries() = default;

std::optional<double> EnamelQueries::room(const glm::dvec3& origin, const glm::dvec3& direction) const {
    const Kernel::Ray_3 ray(toPoint(origin), Kernel::Vector_3(direction.x, direction.y, direction.z));
    std::optional<double> hit = firstHit(trees_->surface, ray);
    if (!trees_->caps.empty()) {
        const std::optional<double> cap_hit = firstHit(trees_->cap_tree, ray);
        if (cap_hit && (!hit || *cap_hit < *hit)) hit = cap_hit;
    }
    return hit;
}

glm::dvec3 EnamelQueries::closestPoint(const glm::dvec3& p) const {
    const Point q = trees_->surface.closest_point(toPoint(p));
    return {q.x(), q.y(), q.z()};
}

}  // namespace opal::dentine
