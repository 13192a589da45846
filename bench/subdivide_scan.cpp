// Makes a large scene for the frame benchmarks from a real scan: every triangle split into four
// at its edge midpoints, N times. The shape and the pixels it covers stay the same, so the
// frame-time difference to the original is what the triangle count costs.
//
//   opal-bench-subdivide SCAN OUT.ply [TIMES=2]

#include "SplitInFour.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <cstdio>
#include <cstdlib>
#include <string>

using Mesh = OpenMesh::TriMesh_ArrayKernelT<>;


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
    for (int i = 0; i < times; ++i) mesh = opal::bench::splitInFour(mesh);
    if (!OpenMesh::IO::write_mesh(mesh, argv[2], OpenMesh::IO::Options::Binary)) {
        std::fprintf(stderr, "%s: %s: cannot write the mesh\n", argv[0], argv[2]);
        return 1;
    }
    std::printf("%s: %zu triangles\n", argv[2], mesh.n_faces());
    return 0;
}
