#include "opal/mesh/MeshAdjacency.h"

#include "opal/util/ParallelFor.h"

namespace opal {

// On all cores: each vertex's neighbours and faces counted, the counts summed into where each
// vertex's lists begin, then the lists filled, and each face's corners and neighbours; every list
// in the order of the mesh's circulators, as a loop over the vertices on one core lays them out.
MeshAdjacency::MeshAdjacency(const ToothMesh& mesh) {
    const std::size_t vertices = mesh.n_vertices(), faces = mesh.n_faces();
    neighbour_start_.assign(vertices + 1, 0);
    face_start_.assign(vertices + 1, 0);
    parallelFor(vertices, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const ToothMesh::VertexHandle v{int(i)};
            std::uint32_t neighbours = 0, around = 0;
            for (const auto w : mesh.vv_range(v)) (void)w, ++neighbours;
            for (const auto f : mesh.vf_range(v)) (void)f, ++around;
            neighbour_start_[i + 1] = neighbours, face_start_[i + 1] = around;
        }
    }, 4096);
    for (std::size_t i = 0; i < vertices; ++i) neighbour_start_[i + 1] += neighbour_start_[i], face_start_[i + 1] += face_start_[i];
    neighbours_.resize(neighbour_start_.back());
    faces_.resize(face_start_.back());
    parallelFor(vertices, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const ToothMesh::VertexHandle v{int(i)};
            std::uint32_t next = neighbour_start_[i];
            for (const auto w : mesh.vv_range(v)) neighbours_[next++] = w.idx();
            next = face_start_[i];
            for (const auto f : mesh.vf_range(v)) faces_[next++] = f.idx();
        }
    }, 4096);
    corners_.resize(faces);
    across_.resize(faces);
    parallelFor(faces, [&](std::size_t begin, std::size_t end) {
        for (std::size_t index = begin; index < end; ++index) {
            const ToothMesh::FaceHandle f{int(index)};
            std::array<ToothMesh::HalfedgeHandle, 3> h;
            int k = 0;
            for (const auto edge : mesh.fh_range(f)) h[std::size_t(k++)] = edge;
            // fv_range gives the vertex each half-edge leads to; the edge from corner k to corner
            // k + 1 is the next half-edge.
            for (std::size_t c = 0; c < 3; ++c) {
                corners_[index][c] = mesh.to_vertex_handle(h[c]).idx();
                const auto opposite = mesh.opposite_halfedge_handle(h[(c + 1) % 3]);
                across_[index][c] = mesh.is_boundary(opposite) ? -1 : mesh.face_handle(opposite).idx();
            }
        }
    }, 4096);
}

}  // namespace opal
