#include "DentineChecks.h"

#include "opal/layers/EnamelThickness.h"
#include "opal/layers/ToothFrame.h"
#include "opal/mesh/BoundaryLoops.h"
#include "opal/mesh/MeshCleanup.h"
#include "opal/mesh/MeshGeometry.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/intersection.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <optional>
#include <vector>

namespace opal::checks {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<ToothMesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

// The enamel closed by caps over its holes: "inside" for a crown shell (b). A cap triangle
// whose edge the surface already has twice (a chord between two margin vertices, common on a
// ragged cut) cannot join the half-edge mesh: it goes in with corners of its own, at the same
// positions, so the closure is geometric, which is all that the inside test and the rays need.
ToothMesh capped(const ToothMesh& enamel) {
    ToothMesh closed = enamel;
    for (const BoundaryLoop& loop : boundaryLoops(enamel))
        for (const auto& t : capTriangles(enamel, loop)) {
            const ToothMesh::VertexHandle corners[3] = {loop.vertices[t[0]], loop.vertices[t[1]], loop.vertices[t[2]]};
            if (closed.add_face(corners[0], corners[1], corners[2]).is_valid()) continue;
            closed.add_face(closed.add_vertex(enamel.point(corners[0])), closed.add_vertex(enamel.point(corners[1])),
                            closed.add_vertex(enamel.point(corners[2])));
        }
    return closed;
}

// Whether the holes cap into a closed surface: every margin vertex lies on one loop, once, and no
// two at one point (a sheet whose cut meets itself at a vertex has no inside; the import splits
// such a vertex into one per fan of faces, at the same point).
bool capsClose(const ToothMesh& enamel) {
    std::vector<int> on_loops(enamel.n_vertices(), 0);
    std::vector<std::array<float, 3>> rim;
    for (const BoundaryLoop& loop : boundaryLoops(enamel))
        for (const auto v : loop.vertices) {
            if (++on_loops[std::size_t(v.idx())] > 1) return false;
            const auto& p = enamel.point(v);
            rim.push_back({p[0], p[1], p[2]});
        }
    std::sort(rim.begin(), rim.end());
    return std::adjacent_find(rim.begin(), rim.end()) == rim.end();
}

using TriangleTree = Tree;

// Inside a geometrically closed surface: an odd number of crossings along most of three rays in
// unrelated directions (a ray through an edge or a corner counts it twice; the vote outweighs it).
bool insideByRays(const TriangleTree& tree, const Kernel::Point_3& p) {
    static const Kernel::Vector_3 directions[3] = {{0.5377, 0.8163, 0.2108}, {-0.7071, 0.3162, -0.6325}, {0.2673, -0.5345, 0.8018}};
    int odd = 0;
    for (const auto& d : directions) odd += tree.number_of_intersected_primitives(Kernel::Ray_3(p, d)) % 2;
    return odd >= 2;
}

// The winding number of the closed surface around p: the solid angle of its triangles seen from
// p (Van Oosterom and Strackee), over 4 pi. 1 inside, 0 outside; where the surface passes through
// itself, 2 in the overlap, which a count of crossings along a ray (odd: inside) calls outside.
double windingNumber(const ToothMesh& closed, const glm::dvec3& p) {
    double solid_angle = 0.0;
    for (const auto f : closed.faces()) {
        glm::dvec3 c[3];
        int k = 0;
        for (const auto v : closed.fv_range(f)) c[k++] = toGlm(closed.point(v)) - p;
        const double la = glm::length(c[0]), lb = glm::length(c[1]), lc = glm::length(c[2]);
        const double numerator = glm::dot(c[0], glm::cross(c[1], c[2]));
        const double denominator = la * lb * lc + glm::dot(c[0], c[1]) * lc + glm::dot(c[1], c[2]) * la + glm::dot(c[2], c[0]) * lb;
        solid_angle += 2.0 * std::atan2(numerator, denominator);
    }
    return solid_angle / (4.0 * 3.14159265358979323846);
}

glm::dvec3 unitFaceNormal(const ToothMesh& mesh, ToothMesh::FaceHandle f) {
    const auto n = mesh.calc_face_normal(f);
    return glm::normalize(glm::dvec3(n[0], n[1], n[2]));
}

// The angle-weighted pseudonormal of the sheet at `closest`, its closest point on `face`
// (Bærentzen and Aanæs): the face's normal inside it, the mean of the two faces' normals on an
// edge, the angle-weighted mean of the faces' normals around a corner. Which side of the surface
// a point lies on is the sign of (point - closest) along it; a face's own normal decides wrongly
// where the closest point is an edge or a corner and the point lies beside the face.
glm::dvec3 pseudoNormal(const ToothMesh& mesh, ToothMesh::FaceHandle face, const glm::dvec3& closest) {
    ToothMesh::VertexHandle corner[3];
    glm::dvec3 q[3];
    int k = 0;
    for (const auto v : mesh.fv_range(face)) corner[k] = v, q[k] = toGlm(mesh.point(v)), ++k;
    // Barycentric coordinates of the closest point.
    const glm::dvec3 e1 = q[1] - q[0], e2 = q[2] - q[0], r = closest - q[0];
    const double d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
    const double denominator = d11 * d22 - d12 * d12;
    if (!(denominator > 0.0)) return unitFaceNormal(mesh, face);
    const double b1 = (d22 * glm::dot(r, e1) - d12 * glm::dot(r, e2)) / denominator;
    const double b2 = (d11 * glm::dot(r, e2) - d12 * glm::dot(r, e1)) / denominator;
    const double weight[3] = {1.0 - b1 - b2, b1, b2};
    constexpr double on = 1e-7;
    int zeros = 0, nonzero = -1;
    for (int i = 0; i < 3; ++i)
        if (weight[i] < on) ++zeros;
        else nonzero = i;
    if (zeros >= 2) {  // a corner: the faces around it, each by its angle there
        const ToothMesh::VertexHandle v = corner[nonzero];
        glm::dvec3 sum(0.0);
        for (const auto h : mesh.voh_range(v)) {
            const auto f = mesh.face_handle(h);
            if (!f.is_valid()) continue;
            const glm::dvec3 a = toGlm(mesh.point(mesh.to_vertex_handle(h))) - toGlm(mesh.point(v));
            const glm::dvec3 b = toGlm(mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)))) - toGlm(mesh.point(v));
            const double angle = std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0));
            sum += angle * unitFaceNormal(mesh, f);
        }
        return sum;
    }
    if (zeros == 1) {  // an edge, the one opposite the corner of weight zero: its two faces
        const int i = weight[0] < on ? 0 : weight[1] < on ? 1 : 2;
        const auto h = mesh.find_halfedge(corner[(i + 1) % 3], corner[(i + 2) % 3]);
        glm::dvec3 sum = unitFaceNormal(mesh, face);
        if (h.is_valid()) {
            const auto other = mesh.face_handle(h) == face ? mesh.opposite_face_handle(h) : mesh.face_handle(h);
            if (other.is_valid()) sum += unitFaceNormal(mesh, other);
        }
        return sum;
    }
    return unitFaceNormal(mesh, face);
}

double percentile(std::vector<double> values, double fraction) {
    if (values.empty()) return 0.0;
    const auto at = values.begin() + std::ptrdiff_t(std::min(values.size() - 1, std::size_t(fraction * double(values.size()))));
    std::nth_element(values.begin(), at, values.end());
    return *at;
}
}  // namespace

DentineChecks checkDentine(const Tooth& tooth, const ToothMesh& dentine, bool count_self_intersections) {
    DentineChecks g;
    const ToothMesh& enamel = tooth.enamel();
    if (count_self_intersections) {
        std::vector<std::pair<ToothMesh::FaceHandle, ToothMesh::FaceHandle>> pairs;
        CGAL::Polygon_mesh_processing::self_intersections(faces(dentine), dentine, std::back_inserter(pairs));
        g.self_intersections = pairs.size();
    } else {
        g.self_intersections = CGAL::Polygon_mesh_processing::does_self_intersect(dentine) ? 1 : 0;
    }
    g.crosses_enamel = CGAL::Polygon_mesh_processing::do_intersect(dentine, enamel);
    Tree enamel_surface(faces(enamel).first, faces(enamel).second, enamel);
    if (g.crosses_enamel)
        for (const auto f : dentine.faces()) {
            std::vector<Kernel::Point_3> corners;
            for (const auto v : dentine.fv_range(f)) {
                const auto& p = dentine.point(v);
                corners.emplace_back(p[0], p[1], p[2]);
            }
            if (enamel_surface.do_intersect(Kernel::Triangle_3(corners[0], corners[1], corners[2]))) ++g.enamel_crossing_faces;
        }

    const ToothMesh closed = capped(enamel);
    // A sheet whose holes do not cap into a closed surface (an intraoral scan's ragged gum line
    // meets itself at single vertices) has no inside; there a vertex is outside when it lies on
    // the outer side of the sheet at its closest point (by the pseudonormal there).
    g.enamel_has_inside = capsClose(enamel);
    if (!g.enamel_has_inside) {
        Tree sheet(faces(enamel).first, faces(enamel).second, enamel);
        sheet.accelerate_distance_queries();
        for (const auto v : dentine.vertices()) {
            if (enamel.is_boundary(v) || dentine.is_isolated(v)) continue;
            const auto& p = dentine.point(v);
            const auto [closest, face] = sheet.closest_point_and_primitive(Kernel::Point_3(p[0], p[1], p[2]));
            const glm::dvec3 at(closest.x(), closest.y(), closest.z());
            if (glm::dot(toGlm(p) - at, pseudoNormal(enamel, face, at)) >= 0.0) ++g.outside;
        }
    } else {
        // A closure with chord caps of their own corners is closed geometrically but not as a
        // half-edge mesh, which Side_of_triangle_mesh asks for: rays count its crossings then.
        const bool closed_mesh = CGAL::is_closed(closed);
        std::optional<CGAL::Side_of_triangle_mesh<ToothMesh, Kernel>> side;
        std::optional<TriangleTree> soup;
        if (closed_mesh)
            side.emplace(closed);
        else
            soup.emplace(faces(closed).first, faces(closed).second, closed);
        for (const auto v : dentine.vertices()) {
            // A margin vertex lies in the cap's plane; a vertex whose faces were all left out is
            // no part of the dentine's surface.
            if (enamel.is_boundary(v) || dentine.is_isolated(v)) continue;
            const auto& p = dentine.point(v);
            const Kernel::Point_3 q(p[0], p[1], p[2]);
            // A surface that passes through itself has no inside by the parity of crossings: where
            // it overlaps itself a ray counts two walls. There the winding number decides (inside:
            // at least one half), which for a surface that does not cross itself agrees.
            if (!(closed_mesh ? (*side)(q) == CGAL::ON_BOUNDED_SIDE : insideByRays(*soup, q)) &&
                windingNumber(closed, toGlm(p)) < 0.5)
                ++g.outside;
        }
    }

    // (c): the distance from each dentine vertex to the enamel against t(v), where a ray along
    // the inward normal finds the tooth thicker than 2t.
    const layers::ToothFrame frame = layers::toothFrame(enamel, tooth.heightAxis());
    const std::vector<double> t = layers::enamelThickness(enamel, frame, tooth.enamelThickness());
    // The room is found against the capped enamel; the distance is to the enamel itself (a cap
    // over a crown's margin is no enamel).
    Tree surface(faces(closed).first, faces(closed).second, closed);
    enamel_surface.accelerate_distance_queries();
    std::size_t within = 0;
    std::vector<double> errors;
    const double start = 1e-5 * boundingBox(enamel).diagonal();
    for (const auto v : enamel.vertices()) {
        if (enamel.is_boundary(v)) continue;
        const glm::dvec3 n = -glm::normalize(toGlm(enamel.normal(v)));
        const glm::dvec3 o = toGlm(enamel.point(v)) + start * n;
        const auto hit = surface.first_intersection(Kernel::Ray_3({o.x, o.y, o.z}, Kernel::Vector_3(n.x, n.y, n.z)));
        if (!hit) continue;
        const auto* p = boost::get<Kernel::Point_3>(&hit->first);
        if (!p || std::sqrt(CGAL::squared_distance(*p, Kernel::Point_3(o.x, o.y, o.z))) <= 2.0 * t[v.idx()]) continue;
        ++g.checked_for_distance;
        const auto& d = dentine.point(v);
        const double distance = std::sqrt(enamel_surface.squared_distance(Kernel::Point_3(d[0], d[1], d[2])));
        if (std::abs(distance - t[v.idx()]) <= 0.25 * t[v.idx()]) ++within;
        errors.push_back(std::abs(distance - t[v.idx()]) / t[v.idx()]);
    }
    g.error_p50 = percentile(errors, 0.50);
    g.error_p95 = percentile(errors, 0.95);
    g.error_p99 = percentile(errors, 0.99);
    g.within_quarter_fraction = g.checked_for_distance ? double(within) / double(g.checked_for_distance) : 0.0;

    // The enamel's faces, in order and with the same corners, but for those left out where the
    // scan has no inside; and a manifold (one fan of faces around every vertex).
    g.same_connectivity = dentine.n_vertices() == enamel.n_vertices() && dentine.n_faces() <= enamel.n_faces();
    auto cornersOf = [](const ToothMesh& mesh, int face) {
        std::array<int, 3> corners{};
        auto v = mesh.cfv_iter(ToothMesh::FaceHandle(face));
        for (int k = 0; k < 3; ++k, ++v) corners[std::size_t(k)] = v->idx();
        return corners;
    };
    int next_enamel_face = 0;
    for (const auto f : dentine.faces()) {
        const std::array<int, 3> corners = cornersOf(dentine, f.idx());
        while (next_enamel_face < int(enamel.n_faces()) && cornersOf(enamel, next_enamel_face) != corners) ++next_enamel_face;
        if (next_enamel_face == int(enamel.n_faces())) g.same_connectivity = false;
        ++next_enamel_face;
    }
    for (const auto v : dentine.vertices())
        g.same_connectivity = g.same_connectivity && (dentine.is_manifold(v) || !enamel.is_manifold(v));
    g.left_out_faces = enamel.n_faces() - std::min(enamel.n_faces(), dentine.n_faces());
    g.outward = cappedSignedVolume(dentine) > 0.0;
    return g;
}


}  // namespace opal::checks
