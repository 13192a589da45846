#include "opal/mesh/MeshAdjacency.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

using namespace opal;

namespace {
// A 3 x 3 grid of unit squares, two triangles each: interior vertices have six neighbours,
// corners two or three, and the border edges have no face across them.
ToothMesh gridSheet() {
    ToothMesh mesh;
    std::vector<ToothMesh::VertexHandle> v;
    for (int y = 0; y <= 3; ++y)
        for (int x = 0; x <= 3; ++x) v.push_back(mesh.add_vertex({float(x), float(y), 0.f}));
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x) {
            const auto a = v[y * 4 + x], b = v[y * 4 + x + 1], c = v[(y + 1) * 4 + x + 1], d = v[(y + 1) * 4 + x];
            mesh.add_face(a, b, c);
            mesh.add_face(a, c, d);
        }
    return mesh;
}
}  // namespace

TEST(MeshAdjacency, GivesTheNeighboursAndFacesOfEachVertexInTheCirculatorsOrder) {
    const ToothMesh mesh = gridSheet();
    const MeshAdjacency adjacency(mesh);
    ASSERT_EQ(adjacency.vertexCount(), 16u);
    ASSERT_EQ(adjacency.faceCount(), 18u);
    for (const auto v : mesh.vertices()) {
        std::vector<int> neighbours, faces;
        for (const auto w : mesh.vv_range(v)) neighbours.push_back(w.idx());
        for (const auto f : mesh.vf_range(v)) faces.push_back(f.idx());
        const auto n = adjacency.neighbours(v.idx()), f = adjacency.faces(v.idx());
        EXPECT_EQ(std::vector<int>(n.begin(), n.end()), neighbours) << "vertex " << v.idx();
        EXPECT_EQ(std::vector<int>(f.begin(), f.end()), faces) << "vertex " << v.idx();
    }
    // An interior vertex of this grid has six neighbours; the corner (0, 0) has three (two
    // triangles meet there), the corner (3, 0) two.
    EXPECT_EQ(adjacency.neighbours(5).size(), 6u);
    EXPECT_EQ(adjacency.neighbours(0).size(), 3u);
    EXPECT_EQ(adjacency.neighbours(3).size(), 2u);
}

TEST(MeshAdjacency, GivesEachFacesCornersAndTheFaceAcrossEachEdge) {
    const ToothMesh mesh = gridSheet();
    const MeshAdjacency adjacency(mesh);
    std::size_t boundary_edges = 0;
    for (const auto f : mesh.faces()) {
        std::vector<int> corners;
        for (const auto v : mesh.fv_range(f)) corners.push_back(v.idx());
        const auto& c = adjacency.corners(f.idx());
        EXPECT_EQ(std::vector<int>(c.begin(), c.end()), corners) << "face " << f.idx();
        for (int k = 0; k < 3; ++k) {
            const int g = adjacency.across(f.idx())[std::size_t(k)];
            if (g < 0) {
                ++boundary_edges;
                continue;
            }
            // The face across shares the edge from corner k to corner k + 1, and is another face.
            EXPECT_NE(g, f.idx());
            const auto& d = adjacency.corners(g);
            for (const int corner : {c[std::size_t(k)], c[std::size_t((k + 1) % 3)]})
                EXPECT_NE(std::find(d.begin(), d.end(), corner), d.end()) << "face " << f.idx() << " edge " << k;
        }
    }
    // The grid's border: 3 edges a side.
    EXPECT_EQ(boundary_edges, 12u);
}
