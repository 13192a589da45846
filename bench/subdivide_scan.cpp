// Makes a large scene for the frame benchmarks from a real scan: every triangle split into four
// at its edge midpoints, N times. The shape and the pixels it covers stay the same, so the
// frame-time difference to the original is what the triangle count costs.
//
//   opal-bench-subdivide SCAN OUT.ply [TIMES=2]
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <unordered_map>
#include <vector>

using Mesh = OpenMesh::TriMesh_ArrayKernelT<>;

namespace {
Mesh splitInFour(const Mesh& in) {
    Mesh out;
    for (const auto v : in.vertices()) out.add_vertex(in.point(v));
    // One midpoint per edge, shared by the two faces beside it.
    std::vector<Mesh::VertexHandle> midpoint(in.n_edges());
    for (const auto e : in.edges()) {
        const auto h = in.halfedge_handle(e, 0);
        midpoint[e.idx()] = out.add_vertex(0.5f * (in.point(in.from_vertex_handle(h)) + in.point(in.to_vertex_handle(h))));
    }
    for (const auto f : in.faces()) {
        Mesh::VertexHandle corner[3], middle[3];
        int i = 0;
        for (const auto h : in.fh_range(f)) {
            corner[i] = Mesh::VertexHandle(in.from_vertex_handle(h).idx());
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
}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s SCAN OUT.ply [TIMES=2]\n", argv[0]);
        return 2;
    }
    Mesh mesh;
    if (!OpenMesh::IO::read_mesh(mesh, argv[1])) {
        std::fprintf(stderr, "%s: %s: cannot read the scan\n", argv[0], argv[1]);
        return 1;
    }
    const int times = argc > 3 ? std::atoi(argv[3]) : 2;
    for (int i = 0; i < times; ++i) mesh = splitInFour(mesh);
    if (!OpenMesh::IO::write_mesh(mesh, argv[2], OpenMesh::IO::Options::Binary)) {
        std::fprintf(stderr, "%s: %s: cannot write the mesh\n", argv[0], argv[2]);
        return 1;
    }
    std::printf("%s: %zu triangles\n", argv[2], mesh.n_faces());
    return 0;
}
