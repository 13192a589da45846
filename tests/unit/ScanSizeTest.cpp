#include "opal/scene/ScanSize.h"

#include <gtest/gtest.h>

using namespace opal;

namespace {
// A closed box of the given extents (mm), the size of what a scan shows.
ToothMesh box(double x, double y, double z) {
    ToothMesh mesh;
    ToothMesh::VertexHandle v[8];
    for (int i = 0; i < 8; ++i)
        v[i] = mesh.add_vertex({float(i & 1 ? x : 0.0), float(i & 2 ? y : 0.0), float(i & 4 ? z : 0.0)});
    const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                              {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    for (const auto& f : faces) mesh.add_face(v[f[0]], v[f[1]], v[f[2]]);
    return mesh;
}

ScanSize sizeOf(const ToothMesh& mesh) { return checkScanSize({&mesh}); }
}  // namespace

TEST(ScanSize, TeethAndArchesInMillimetresArePlausible) {
    // A molar crown, an incisor with its root (long, but narrow across the crown), a lower arch,
    // a stone cast with its base.
    for (const ToothMesh& mesh : {box(11, 10, 7.5), box(7, 6, 23), box(60, 50, 15), box(62, 55, 30)}) {
        const ScanSize size = sizeOf(mesh);
        EXPECT_TRUE(size.plausible) << size.problem;
        EXPECT_EQ(size.suggested_scale, 1.0);
        EXPECT_TRUE(size.problem.empty());
    }
    EXPECT_FALSE(sizeOf(box(11, 10, 7.5)).arch);
    EXPECT_FALSE(sizeOf(box(7, 6, 23)).arch);
    EXPECT_TRUE(sizeOf(box(60, 50, 15)).arch);
}

TEST(ScanSize, AToothTenTimesTooLargeIsReportedWithTheFactorThatFitsIt) {
    // The low-poly incisor as it came: 73 x 67 x 87 "mm".
    const ScanSize size = sizeOf(box(73.1, 67.0, 86.7));
    EXPECT_FALSE(size.plausible);
    EXPECT_FALSE(size.arch);
    EXPECT_DOUBLE_EQ(size.suggested_scale, 0.1);
    EXPECT_NE(size.problem.find("73.1 x 86.7 mm, larger than any tooth"), std::string::npos) << size.problem;
    EXPECT_NE(size.problem.find("Scaled by 0.1 it would be a single tooth 7.31 mm across its crown"), std::string::npos) << size.problem;
    // Scaled by it, it is plausible.
    EXPECT_TRUE(sizeOf(scaledMesh(box(73.1, 67.0, 86.7), size.suggested_scale)).plausible);
}

TEST(ScanSize, MetresAndInchesAreFoundByWhatTheyWouldMake) {
    // An arch in metres: 6 cm across reads 0.06.
    const ScanSize metres = sizeOf(box(0.060, 0.050, 0.015));
    EXPECT_FALSE(metres.plausible);
    EXPECT_DOUBLE_EQ(metres.suggested_scale, 1000.0);
    EXPECT_NE(metres.problem.find("smaller than any tooth"), std::string::npos) << metres.problem;
    // A molar crown in inches (0.43 x 0.39 x 0.30 in): 25.4 makes it a crown of 10 mm, where 10
    // would make it 3.9 mm, and 1000 a tooth of 390 mm.
    EXPECT_DOUBLE_EQ(sizeOf(box(0.43, 0.39, 0.30)).suggested_scale, 25.4);
    // An arch in tenths of a millimetre, or in micrometres.
    EXPECT_DOUBLE_EQ(sizeOf(box(600, 500, 150)).suggested_scale, 0.1);
    EXPECT_DOUBLE_EQ(sizeOf(box(60000, 50000, 15000)).suggested_scale, 0.001);
}

TEST(ScanSize, ThreeOrMoreSurfacesAreAnArchAndScalingKeepsTheFrame) {
    // Three teeth of one file side by side: an arch's limits, not a tooth's.
    const ToothMesh a = box(9, 8, 10), b = scaledMesh(box(9, 8, 10), 1.0), c = box(9, 8, 10);
    EXPECT_TRUE(checkScanSize({&a, &b, &c}).arch);
    // About the origin: a point at (10, 20, 30) goes to (1, 2, 3).
    ToothMesh moved = box(1, 1, 1);
    for (const auto v : moved.vertices()) moved.set_point(v, moved.point(v) + ToothMesh::Point(10, 20, 30));
    const ToothMesh scaled = scaledMesh(moved, 0.1);
    EXPECT_NEAR(scaled.point(scaled.vertex_handle(0))[0], 1.0, 1e-6);
    EXPECT_NEAR(scaled.point(scaled.vertex_handle(0))[1], 2.0, 1e-6);
    EXPECT_NEAR(scaled.point(scaled.vertex_handle(0))[2], 3.0, 1e-6);
    EXPECT_EQ(scaled.n_faces(), moved.n_faces());
}
