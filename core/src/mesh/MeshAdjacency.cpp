#include "opal/mesh/MeshAdjacency.h"

namespace opal {

MeshAdjacency::MeshAdjacency(const ToothMesh& mesh) {
    const std::size_t vertices = mesh.n_vertices(), faces = mesh.n_faces();
    neighbour_start_.reserve(vertices + 1);
    face_start_.reserve(vertices + 1);
    neighbours_.reserve(2 * mesh.n_edges());
    faces_.reserve(3 * faces);
    for (const auto v : mesh.vertices()) {
        neighbour_start_.push_back(std::uint32_t(neighbours_.size()));
        face_start_.push_back(std::uint32_t(faces_.size()));
        for (const auto w : mesh.vv_range(v)) neighbours_.push_back(w.idx());
        for (const auto f : mesh.vf_range(v)) faces_.push_back(f.idx());
    }
    neighbour_start_.push_back(std::uint32_t(neighbours_.size()));
    face_start_.push_back(std::uint32_t(faces_.size()));
    corners_.resize(faces);
    across_.resize(faces);
    for (const auto f : mesh.faces()) {
        std::array<ToothMesh::HalfedgeHandle, 3> h;
        int k = 0;
        for (const auto edge : mesh.fh_range(f)) h[std::size_t(k++)] = edge;
        // fv_range gives the vertex each half-edge leads to; the edge from corner k to corner
        // k + 1 is the next half-edge.
        for (std::size_t c = 0; c < 3; ++c) {
            corners_[std::size_t(f.idx())][c] = mesh.to_vertex_handle(h[c]).idx();
            const auto opposite = mesh.opposite_halfedge_handle(h[(c + 1) % 3]);
            across_[std::size_t(f.idx())][c] = mesh.is_boundary(opposite) ? -1 : mesh.face_handle(opposite).idx();
        }
    }
}

}  // namespace opal
