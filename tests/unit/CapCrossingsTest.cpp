#include "opal/mesh/BoundaryLoops.h"
#include "opal/mesh/CapCrossings.h"

#include <gtest/gtest.h>

using namespace opal;

namespace {
// A unit box open at the top, its bottom a tent of four triangles whose apex is at `apex_height`:
// below the rim it is a cup, which the cap over its rim closes; above it the tent pokes through
// the opening, as the teeth of an arch scanned as one sheet rise through a cap over its cut edge.
ToothMesh openBox(double apex_height) {
    ToothMesh mesh;
    auto at = [&](double x, double y, double z) { return mesh.add_vertex({float(x), float(y), float(z)}); };
    const ToothMesh::VertexHandle b[4] = {at(0, 0, 0), at(1, 0, 0), at(1, 1, 0), at(0, 1, 0)};
    const ToothMesh::VertexHandle t[4] = {at(0, 0, 1), at(1, 0, 1), at(1, 1, 1), at(0, 1, 1)};
    const auto apex = at(0.5, 0.5, apex_height);
    for (int i = 0; i < 4; ++i) {
        const int j = (i + 1) % 4;
        mesh.add_face(b[i], b[j], t[j]);  // the walls, wound outward
        mesh.add_face(b[i], t[j], t[i]);
        mesh.add_face(b[i], apex, b[j]);  // the bottom
    }
    return mesh;
}

bool anyCapCrosses(const ToothMesh& mesh) {
    bool crosses = false;
    for (const BoundaryLoop& loop : boundaryLoops(mesh)) crosses = crosses || capCrossesSurface(mesh, loop, capTriangles(mesh, loop));
    return crosses;
}
}  // namespace

TEST(CapCrossings, ACupsCapClosesItAndATentThroughTheOpeningCrossesIt) {
    const ToothMesh cup = openBox(-0.2);
    ASSERT_EQ(boundaryLoops(cup).size(), 1u);
    EXPECT_EQ(cup.n_faces(), 12u);
    EXPECT_FALSE(anyCapCrosses(cup));
    EXPECT_FALSE(anyCapCrosses(openBox(0.9))) << "a tent under the rim";
    EXPECT_TRUE(anyCapCrosses(openBox(2.0))) << "the tent's edges pass through the cap";
}
