#include "opal/mesh/Brush.h"
#include "opal/mesh/MeshGeometry.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace opal;

namespace {
// A flat 11 x 11 grid of unit squares in z = 0, facing +z.
ToothMesh flatGrid() {
    ToothMesh mesh;
    std::vector<ToothMesh::VertexHandle> grid;
    for (int y = 0; y <= 10; ++y)
        for (int x = 0; x <= 10; ++x) grid.push_back(mesh.add_vertex({float(x), float(y), 0.f}));
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 10; ++x) {
            const auto a = grid[y * 11 + x], b = grid[y * 11 + x + 1], c = grid[(y + 1) * 11 + x + 1], d = grid[(y + 1) * 11 + x];
            mesh.add_face(a, b, c);
            mesh.add_face(a, c, d);
        }
    recomputeNormals(mesh);
    return mesh;
}
}  // namespace

TEST(Brush, PushesAlongTheNormalsWithACosineFallOffToTheRadius) {
    const ToothMesh flat = flatGrid();
    const ToothMesh stroked = brushed(flat, {5.0, 5.0, 0.0}, 3.0, 0.4);
    ASSERT_EQ(stroked.n_vertices(), flat.n_vertices());
    for (const auto v : flat.vertices()) {
        const glm::dvec3 before = toGlm(flat.point(v)), after = toGlm(stroked.point(v));
        const double distance = glm::length(before - glm::dvec3(5.0, 5.0, 0.0));
        const double expected = distance < 3.0 ? 0.4 * 0.5 * (1.0 + std::cos(M_PI * distance / 3.0)) : 0.0;
        EXPECT_NEAR(after.z, expected, 1e-6) << "at " << before.x << ", " << before.y;
        EXPECT_EQ(after.x, before.x);  // along the normal (+z) only
        EXPECT_EQ(after.y, before.y);
    }
    // The centre moved the full depth; a negative depth pulls in.
    EXPECT_NEAR(toGlm(brushed(flat, {5.0, 5.0, 0.0}, 3.0, -0.4).point(ToothMesh::VertexHandle(5 * 11 + 5))).z, -0.4, 1e-6);
    // Normals follow the new shape: on the bump's flank they tilt away from the centre.
    const auto flank = ToothMesh::VertexHandle(5 * 11 + 6);
    EXPECT_GT(stroked.normal(flank)[0], 0.05f);
}
