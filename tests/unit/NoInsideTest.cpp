#include "NoInside.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

using namespace opal;
using namespace opal::dentine;

namespace {
// A flat grid of n x n unit squares in the z = 0 plane, two triangles each, wound
// counter-clockwise seen from +z. Face 2 (y n + x) + k is square (x, y)'s triangle k.
ToothMesh flatGrid(int n) {
    ToothMesh mesh;
    std::vector<ToothMesh::VertexHandle> grid;
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x) grid.push_back(mesh.add_vertex({float(x), float(y), 0.f}));
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const auto a = grid[y * (n + 1) + x], b = grid[y * (n + 1) + x + 1], c = grid[(y + 1) * (n + 1) + x + 1],
                       d = grid[(y + 1) * (n + 1) + x];
            mesh.add_face(a, b, c);
            mesh.add_face(a, c, d);
        }
    return mesh;
}

std::vector<std::array<int, 3>> cornersOfEveryFace(const ToothMesh& mesh) {
    std::vector<std::array<int, 3>> corners;
    for (const auto f : mesh.faces()) {
        std::array<int, 3> c{};
        int k = 0;
        for (const auto v : mesh.fv_range(f)) c[std::size_t(k++)] = v.idx();
        corners.push_back(c);
    }
    return corners;
}
}  // namespace

TEST(LeaveOutFaces, KeepsEveryVertexAndTheOtherFacesInTheirOrder) {
    ToothMesh mesh = flatGrid(4);
    std::vector<std::array<int, 3>> expected = cornersOfEveryFace(mesh);
    std::vector<char> leave_out(mesh.n_faces(), 0);
    leave_out[2 * (1 * 4 + 1)] = 1;  // a triangle inside the grid: a hole with one gap at each corner
    expected.erase(expected.begin() + 2 * (1 * 4 + 1));
    EXPECT_EQ(leaveOutFaces(mesh, leave_out), 1u);
    EXPECT_EQ(mesh.n_vertices(), 25u);
    EXPECT_EQ(cornersOfEveryFace(mesh), expected);
    for (const auto v : mesh.vertices()) EXPECT_TRUE(mesh.is_manifold(v)) << v.idx();
}

TEST(LeaveOutFaces, LeavesOutTheFacesAroundAVertexThatWouldKeepTwoFans) {
    ToothMesh mesh = flatGrid(4);
    // Squares (1, 1) and (2, 2) meet at the vertex (2, 2) only: without them, the faces around it
    // form two fans, which no manifold mesh has.
    std::vector<char> leave_out(mesh.n_faces(), 0);
    for (const int square : {1 * 4 + 1, 2 * 4 + 2}) leave_out[2 * square] = leave_out[2 * square + 1] = 1;
    const ToothMesh::VertexHandle pinch(2 * 5 + 2);
    const std::size_t left_out = leaveOutFaces(mesh, leave_out);
    EXPECT_EQ(left_out, 6u);  // the six triangles around the pinch
    EXPECT_EQ(std::count(leave_out.begin(), leave_out.end(), 1), 6) << "the mask says which";
    EXPECT_EQ(mesh.n_faces(), 32u - 6u);
    EXPECT_TRUE(mesh.is_isolated(pinch));
    for (const auto v : mesh.vertices()) EXPECT_TRUE(mesh.is_manifold(v)) << v.idx();
}

TEST(LeaveOutFaces, LeavesAMeshAsItIsWhenNothingIsMarked) {
    ToothMesh mesh = flatGrid(3);
    const auto before = cornersOfEveryFace(mesh);
    std::vector<char> none(mesh.n_faces(), 0);
    EXPECT_EQ(leaveOutFaces(mesh, none), 0u);
    EXPECT_EQ(cornersOfEveryFace(mesh), before);
}

TEST(FoldedCorners, FindsAFlapFoldedBackOntoTheSheetAndNothingOnAFlatOne) {
    ToothMesh mesh = flatGrid(3);
    EXPECT_TRUE(foldedCorners(mesh).empty());
    // A corner of the grid lifted and pulled back over it: the corner square's outer triangle
    // turns over onto the one beside it, its normal nearly opposite theirs.
    const ToothMesh::VertexHandle corner(3);  // (3, 0)
    mesh.set_point(corner, {1.5f, 0.5f, 0.05f});
    const auto folded = foldedCorners(mesh);
    ASSERT_FALSE(folded.empty());
    for (const auto& [f, g] : folded) {
        const auto n = mesh.calc_face_normal(f), m = mesh.calc_face_normal(g);
        EXPECT_LT(OpenMesh::dot(n, m), -0.866f * n.norm() * m.norm());
    }
}
