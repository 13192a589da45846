#include "MeshIntersections.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>

#include <algorithm>
#include <iterator>

namespace opal::dentine {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int>;

Kernel::Triangle_3 triangle(const ToothMesh& mesh, ToothMesh::FaceHandle f) {
    std::array<Kernel::Point_3, 3> p;
    int k = 0;
    for (const auto v : mesh.fv_range(f)) {
        const auto& q = mesh.point(v);
        p[k++] = Kernel::Point_3(q[0], q[1], q[2]);
    }
    return {p[0], p[1], p[2]};
}

template <class Faces>
std::vector<Box> faceBoxes(const ToothMesh& mesh, const Faces& faces) {
    std::vector<Box> boxes;
    for (const auto f : faces) boxes.emplace_back(triangle(mesh, f).bbox(), f.idx());
    return boxes;
}
}  // namespace

std::vector<FacePair> selfIntersections(const ToothMesh& mesh, const std::vector<ToothMesh::FaceHandle>& faces) {
    std::vector<FacePair> pairs;
    CGAL::Polygon_mesh_processing::self_intersections(faces, mesh, std::back_inserter(pairs));
    return pairs;
}

std::vector<FacePair> selfIntersections(const ToothMesh& mesh) {
    std::vector<FacePair> pairs;
    CGAL::Polygon_mesh_processing::self_intersections(faces(mesh), mesh, std::back_inserter(pairs));
    return pairs;
}

std::vector<ToothMesh::FaceHandle> facesCrossing(const ToothMesh& inner, const std::vector<ToothMesh::FaceHandle>& faces,
                                                 const ToothMesh& outer) {
    std::vector<Box> inner_boxes = faceBoxes(inner, faces);
    if (inner_boxes.empty()) return {};
    // Only the outer faces near the inner ones take part: after a local repair those are few.
    CGAL::Bbox_3 near = inner_boxes.front().bbox();
    for (const Box& box : inner_boxes) near += box.bbox();
    std::vector<Box> outer_boxes;
    for (const auto f : outer.faces()) {
        const CGAL::Bbox_3 box = triangle(outer, f).bbox();
        if (CGAL::do_overlap(box, near)) outer_boxes.emplace_back(box, f.idx());
    }
    std::vector<char> crossing(inner.n_faces(), 0);
    CGAL::box_intersection_d(inner_boxes.begin(), inner_boxes.end(), outer_boxes.begin(), outer_boxes.end(),
                             [&](const Box& a, const Box& b) {
                                 if (crossing[a.info()]) return;
                                 if (CGAL::do_intersect(triangle(inner, ToothMesh::FaceHandle(a.info())),
                                                        triangle(outer, ToothMesh::FaceHandle(b.info()))))
                                     crossing[a.info()] = 1;
                             });
    std::vector<ToothMesh::FaceHandle> crossing_faces;
    for (std::size_t i = 0; i < crossing.size(); ++i)
        if (crossing[i]) crossing_faces.emplace_back(int(i));
    return crossing_faces;
}

}  // namespace opal::dentine
