#include "RobustOffset.h"

#include "opal/layers/EnamelThickness.h"
#include "opal/layers/ToothFrame.h"
#include "opal/mesh/BoundaryLoops.h"
#include "opal/mesh/MeshGeometry.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <vector>

namespace opal::dentine {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Ray = Kernel::Ray_3;
using Triangle = Kernel::Triangle_3;

// The enamel itself, through CGAL's OpenMesh graph traits (no copy of the mesh).
using SurfacePrimitive = CGAL::AABB_face_graph_triangle_primitive<ToothMesh>;
using SurfaceTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, SurfacePrimitive>>;
// The caps over its holes, which the mesh does not hold.
using CapPrimitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
using CapTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CapPrimitive>>;

Point toPoint(const glm::dvec3& p) { return {p.x, p.y, p.z}; }

template <class Tree>
std::optional<double> firstHit(const Tree& tree, const Ray& ray) {
    const auto hit = tree.first_intersection(ray);
    if (!hit) return std::nullopt;
    if (const Point* p = boost::get<Point>(&hit->first)) return std::sqrt(CGAL::squared_distance(ray.source(), *p));
    return std::nullopt;  // a segment: the ray runs inside a face; take it as no hit
}
}  // namespace

Result<ToothMesh> offsetDentine(const ToothMesh& enamel, const glm::dvec3& height_axis, const EnamelThickness& thickness,
                                const RobustOffsetOptions& options, RobustOffsetReport* report) {
    const std::size_t n = enamel.n_vertices();
    if (n == 0 || enamel.n_faces() == 0) return makeError("the enamel surface has no faces");
    RobustOffsetReport local_report;
    RobustOffsetReport& out = report ? *report : local_report;
    out = {};

    const layers::ToothFrame frame = layers::toothFrame(enamel, height_axis);
    const std::vector<double> target = layers::enamelThickness(enamel, frame, thickness);
    const double diagonal = boundingBox(enamel).diagonal();
    const glm::dvec3 axis = glm::normalize(height_axis);

    // The inward direction of each vertex: the reversed area-weighted normal; on a margin, in
    // the margin's plane.
    std::vector<glm::dvec3> inward(n);
    for (const auto v : enamel.vertices()) {
        glm::dvec3 d = -toGlm(enamel.normal(v));
        if (enamel.is_boundary(v)) {
            const glm::dvec3 flat = d - glm::dot(d, axis) * axis;
            if (glm::length(flat) > 1e-6) d = flat;
        }
        const double length = glm::length(d);
        inward[v.idx()] = length > 0.0 ? d / length : glm::dvec3(0.0);
    }

    // 1. The room along each inward direction, against the enamel closed by its caps.
    SurfaceTree surface_tree(faces(enamel).first, faces(enamel).second, enamel);
    std::vector<Triangle> caps;
    for (const BoundaryLoop& loop : boundaryLoops(enamel))
        for (const auto& t : capTriangles(enamel, loop))
            caps.emplace_back(toPoint(toGlm(enamel.point(loop.vertices[t[0]]))),
                              toPoint(toGlm(enamel.point(loop.vertices[t[1]]))),
                              toPoint(toGlm(enamel.point(loop.vertices[t[2]]))));
    CapTree cap_tree(caps.begin(), caps.end());
    // The ray starts a little inside, so that it does not hit the faces around its own vertex.
    const double start = 1e-5 * diagonal;
    std::vector<double> room(n, std::numeric_limits<double>::infinity());
    for (const auto v : enamel.vertices()) {
        const glm::dvec3 d = inward[v.idx()];
        if (glm::length(d) == 0.0) continue;
        const glm::dvec3 origin = toGlm(enamel.point(v)) + start * d;
        const Ray ray(toPoint(origin), Vector(d.x, d.y, d.z));
        std::optional<double> hit = firstHit(surface_tree, ray);
        if (!caps.empty()) {
            const std::optional<double> cap_hit = firstHit(cap_tree, ray);
            if (cap_hit && (!hit || *cap_hit < *hit)) hit = cap_hit;
        }
        if (hit) room[v.idx()] = *hit + start;
    }

    // 2. and 3. The offsets, limited by the room and smoothed under that limit.
    std::vector<double> limit(n), offset(n);
    for (std::size_t i = 0; i < n; ++i) {
        limit[i] = std::min(target[i], options.room_fraction * room[i]);
        offset[i] = limit[i];
        if (limit[i] < target[i]) ++out.thinned_vertices;
    }
    std::vector<double> next(n);
    for (int round = 0; round < options.smoothing_rounds; ++round) {
        for (const auto v : enamel.vertices()) {
            // Where there is room for t the offset is t, already smooth (eq. 5 is linear); only
            // the thinned vertices, whose room follows the scan's noise, are smoothed.
            next[v.idx()] = offset[v.idx()];
            if (limit[v.idx()] >= target[v.idx()]) continue;
            double sum = 0.0;
            int count = 0;
            for (const auto w : enamel.vv_range(v)) {
                sum += offset[w.idx()];
                ++count;
            }
            const double mean = count ? sum / count : offset[v.idx()];
            next[v.idx()] = std::min(limit[v.idx()], 0.5 * (offset[v.idx()] + mean));
        }
        offset.swap(next);
    }

    ToothMesh dentine = enamel;
    auto place = [&](ToothMesh::VertexHandle v) {
        const glm::dvec3 p = toGlm(enamel.point(v)) + offset[v.idx()] * inward[v.idx()];
        dentine.set_point(v, OpenMesh::Vec3f(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)));
    };
    for (const auto v : enamel.vertices()) place(v);

    // 4. Repair. Where the offset surface crosses itself, shrink the offsets around the crossing
    // (inward normals that converge over a sharp cusp); where a few rounds of that are not
    // enough (the scan itself folds there, which offsetting copies), also smooth the dentine's
    // positions over the region, which untangles a fold. After the first full check only the faces around the
    // last repairs are checked again, and the whole surface once more at the end.
    std::vector<char> repaired(n, 0);
    std::vector<ToothMesh::FaceHandle> all_faces(dentine.faces_begin(), dentine.faces_end());
    std::vector<ToothMesh::FaceHandle> checked = all_faces;
    bool checking_all = true;
    int round = 0;
    for (;;) {
        std::vector<std::pair<ToothMesh::FaceHandle, ToothMesh::FaceHandle>> crossings;
        CGAL::Polygon_mesh_processing::self_intersections(checked, dentine, std::back_inserter(crossings));
        if (crossings.empty()) {
            if (checking_all) break;
            checked = all_faces;
            checking_all = true;
            continue;
        }
        if (round == options.max_repair_rounds) {
            // A scan that crosses itself (a cast's broken base, a flap of scanner noise) gives
            // an offset that crosses itself around the same places, and the local repair cannot
            // always separate them. Such a dentine is kept, with its crossings reported; on a
            // scan that does not cross itself, a crossing left is a failure.
            if (!checking_all) {
                crossings.clear();
                CGAL::Polygon_mesh_processing::self_intersections(all_faces, dentine, std::back_inserter(crossings));
            }
            std::vector<std::pair<ToothMesh::FaceHandle, ToothMesh::FaceHandle>> own;
            CGAL::Polygon_mesh_processing::self_intersections(faces(enamel), enamel, std::back_inserter(own));
            if (own.empty())
                return makeError("the dentine offset still intersects itself in " + std::to_string(crossings.size()) +
                                 " places after " + std::to_string(round) + " rounds of repair");
            out.inherited_crossings = crossings.size();
            out.scan_crossings = own.size();
            break;
        }
        ++round;
        out.repair_rounds = round;
        // The region: the crossing faces' vertices and, growing with the rounds, their rings.
        std::vector<char> in_region(n, 0);
        std::vector<ToothMesh::VertexHandle> region;
        auto add = [&](ToothMesh::VertexHandle v) {
            if (!in_region[v.idx()]) in_region[v.idx()] = 1, region.push_back(v);
        };
        for (const auto& [f, g] : crossings)
            for (const auto face : {f, g})
                for (const auto v : dentine.fv_range(face)) add(v);
        const int rings = 1 + round / 4;
        for (int ring = 0; ring < rings; ++ring) {
            const std::size_t size = region.size();
            for (std::size_t i = 0; i < size; ++i)
                for (const auto w : dentine.vv_range(region[i])) add(w);
        }
        for (const auto v : region) {
            offset[v.idx()] *= 0.7;
            place(v);
        }
        if (round > 1) {
            for (int pass = 0; pass < 3; ++pass) {
                std::vector<OpenMesh::Vec3f> smoothed;
                smoothed.reserve(region.size());
                // A margin vertex is smoothed along the margin only, so that the margin keeps its
                // place in the cervical plane.
                for (const auto v : region) {
                    const bool margin = dentine.is_boundary(v);
                    OpenMesh::Vec3f sum(0.f);
                    int count = 0;
                    for (const auto w : dentine.vv_range(v)) {
                        if (margin && !dentine.is_boundary(w)) continue;
                        sum += dentine.point(w);
                        ++count;
                    }
                    smoothed.push_back(count ? sum / static_cast<float>(count) : dentine.point(v));
                }
                for (std::size_t i = 0; i < region.size(); ++i) dentine.set_point(region[i], smoothed[i]);
            }
        }
        for (const auto v : region) repaired[v.idx()] = 1;
        // Check again the faces of the region and a ring around it.
        std::vector<char> face_seen(dentine.n_faces(), 0);
        checked.clear();
        for (const auto v : region)
            for (const auto f : dentine.vf_range(v))
                if (!face_seen[f.idx()]) face_seen[f.idx()] = 1, checked.push_back(f);
        checking_all = false;
    }
    out.repaired_vertices = static_cast<std::size_t>(std::count(repaired.begin(), repaired.end(), 1));
    recomputeNormals(dentine);
    return dentine;
}

}  // namespace opal::dentine
