#pragma once
// Every triangle of a mesh split into four at its edge midpoints: the same shape (and pixels) in
// four times the triangles, for the benchmarks of what the triangle count costs. (Midpoints keep
// each old triangle's plane: a subdivided scan is as faceted as the scan.)

#include <vector>

namespace opal::bench {

template <class Mesh>
Mesh splitInFour(const Mesh& in) {
    Mesh out;
    for (const auto v : in.vertices()) out.add_vertex(in.point(v));
    // One midpoint per edge, shared by the two faces beside it.
    std::vector<typename Mesh::VertexHandle> midpoint(in.n_edges());
    for (const auto e : in.edges()) {
        const auto h = in.halfedge_handle(e, 0);
        midpoint[e.idx()] = out.add_vertex(0.5f * (in.point(in.from_vertex_handle(h)) + in.point(in.to_vertex_handle(h))));
    }
    for (const auto f : in.faces()) {
        typename Mesh::VertexHandle corner[3], middle[3];
        int i = 0;
        for (const auto h : in.fh_range(f)) {
            corner[i] = typename Mesh::VertexHandle(in.from_vertex_handle(h).idx());
            middle[i] = midpoint[in.edge_handle(h).idx()];  // between corner[i] and corner[i + 1]
            ++i;
        }
        out.add_face(corner[0], middle[0], middle[2]);
        out.add_face(corner[1], middle[1], middle[0]);
        out.add_face(corner[2], middle[2], middle[1]);
        out.add_face(middle[0], middle[1], middle[2]);
    }
    return out;
}

}  // namespace opal::bench
