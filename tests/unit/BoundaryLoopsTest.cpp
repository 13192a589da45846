#include "opal/mesh/BoundaryLoops.h"
#include "opal/mesh/MeshCleanup.h"
#include "opal/mesh/MeshGeometry.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>

using namespace opal;

namespace {
// A flat U of unit squares in the z = 0 plane, wound counter-clockwise seen from +z: a bottom
// row of five and two arms of four. Its boundary is a horseshoe whose vertex centroid lies in
// the notch, outside the U, where a fan from the centroid folds over itself.
ToothMesh horseshoeSheet() {
    ToothMesh mesh;
    std::vector<ToothMesh::VertexHandle> grid(6 * 6);
    for (int y = 0; y <= 5; ++y)
        for (int x = 0; x <= 5; ++x) grid[y * 6 + x] = mesh.add_vertex({float(x), float(y), 0.f});
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 5; ++x) {
            if (y >= 1 && x >= 1 && x <= 3) continue;  // the notch
            const auto a = grid[y * 6 + x], b = grid[y * 6 + x + 1], c = grid[(y + 1) * 6 + x + 1], d = grid[(y + 1) * 6 + x];
            mesh.add_face(a, b, c);
            mesh.add_face(a, c, d);
        }
    for (const auto v : mesh.vertices())
        if (mesh.is_isolated(v)) mesh.delete_vertex(v, false);
    mesh.garbage_collection();
    return mesh;
}

// A unit box open at the top (z = 1), as a crown shell is open at its margin.
TriangleSoup openBox(glm::dvec3 origin, bool inward) {
    TriangleSoup soup;
    for (int i = 0; i < 8; ++i)
        soup.positions.push_back({float(origin.x + (i & 1)), float(origin.y + ((i >> 1) & 1)), float(origin.z + ((i >> 2) & 1))});
    // The cube's faces without the two of its top (4, 5, 6, 7).
    const std::uint32_t faces[10][3] = {{0, 2, 1}, {1, 2, 3}, {0, 1, 4}, {1, 5, 4}, {2, 6, 3},
                                        {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    for (const auto& f : faces)
        soup.triangles.push_back(inward ? std::array<std::uint32_t, 3>{f[0], f[2], f[1]}
                                        : std::array<std::uint32_t, 3>{f[0], f[1], f[2]});
    return soup;
}
}  // namespace

TEST(BoundaryLoops, FindsTheHorseshoeWoundAgainstTheSurface) {
    const ToothMesh sheet = horseshoeSheet();
    const auto loops = boundaryLoops(sheet);
    ASSERT_EQ(loops.size(), 1u);
    // The outline: 5 + 5 along the outer sides, 5 + 5 across the top of the arms and the notch's
    // bottom, ... every boundary vertex once.
    std::set<int> distinct;
    for (const auto v : loops[0].vertices) distinct.insert(v.idx());
    EXPECT_EQ(distinct.size(), loops[0].vertices.size());
    EXPECT_NEAR(loops[0].length, 5 + 5 + 5 + 1 + 4 + 3 + 4 + 1, 1e-9);
    // The cap closes the sheet from the other side: its normal is -z, its area the U's 13 squares.
    EXPECT_NEAR(loops[0].newell_normal.z, -2.0 * 13.0, 1e-9);
    EXPECT_NEAR(loops[0].newell_normal.x, 0.0, 1e-9);
    // The centroid lies in the notch: a fan from it would not cover the U once.
    EXPECT_GT(loops[0].centroid.y, 1.0);
    EXPECT_GT(loops[0].centroid.x, 1.0);
    EXPECT_LT(loops[0].centroid.x, 4.0);
}

TEST(BoundaryLoops, CapsAHorseshoeOnceWithoutFolding) {
    const ToothMesh sheet = horseshoeSheet();
    const auto loops = boundaryLoops(sheet);
    ASSERT_EQ(loops.size(), 1u);
    const auto triangles = capTriangles(sheet, loops[0]);
    EXPECT_EQ(triangles.size(), loops[0].vertices.size() - 2);
    double area = 0.0;
    for (const auto& t : triangles) {
        const glm::dvec3 a = toGlm(sheet.point(loops[0].vertices[t[0]]));
        const glm::dvec3 b = toGlm(sheet.point(loops[0].vertices[t[1]]));
        const glm::dvec3 c = toGlm(sheet.point(loops[0].vertices[t[2]]));
        const glm::dvec3 n = glm::cross(b - a, c - a);
        EXPECT_LE(n.z, 1e-12) << "a cap triangle turned over";  // every one faces -z, or is flat
        area += -0.5 * n.z;
    }
    EXPECT_NEAR(area, 13.0, 1e-9);  // covered exactly once
}

// A fan of 24 triangles around the origin whose rim climbs out of its plane twice, as the border
// of a crown split from an arch climbs its sides where it touched its neighbours: z = 0.6 cos 2θ.
ToothMesh saddleFan() {
    ToothMesh mesh;
    const auto centre = mesh.add_vertex({0.f, 0.f, 0.f});
    std::vector<ToothMesh::VertexHandle> rim;
    for (int i = 0; i < 24; ++i) {
        const double a = 2.0 * 3.14159265358979 * i / 24.0;
        rim.push_back(mesh.add_vertex({float(std::cos(a)), float(std::sin(a)), float(0.6 * std::cos(2.0 * a))}));
    }
    for (int i = 0; i < 24; ++i) mesh.add_face(centre, rim[i], rim[(i + 1) % 24]);
    return mesh;
}

double triangleArea(const ToothMesh& mesh, const BoundaryLoop& loop, const std::array<std::uint32_t, 3>& t) {
    const glm::dvec3 a = toGlm(mesh.point(loop.vertices[t[0]])), b = toGlm(mesh.point(loop.vertices[t[1]])),
                     c = toGlm(mesh.point(loop.vertices[t[2]]));
    return 0.5 * glm::length(glm::cross(b - a, c - a));
}

TEST(BoundaryLoops, CapsALoopThatLeavesItsPlaneWithTheLeastArea) {
    const ToothMesh fan = saddleFan();
    const auto loops = boundaryLoops(fan);
    ASSERT_EQ(loops.size(), 1u);
    const BoundaryLoop& loop = loops[0];
    const std::size_t n = loop.vertices.size();
    const auto cap = capTriangles(fan, loop);
    ASSERT_EQ(cap.size(), n - 2);
    // Every rim edge is an edge of the cap, once, and no corner is a new one.
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (const auto& t : cap)
        for (int k = 0; k < 3; ++k) {
            ASSERT_LT(t[k], n);
            edges.insert({t[k], t[(k + 1) % 3]});
        }
    for (std::uint32_t i = 0; i < n; ++i) EXPECT_TRUE(edges.count({i, std::uint32_t((i + 1) % n)})) << "rim edge " << i;
    double area = 0.0;
    for (const auto& t : cap) area += triangleArea(fan, loop, t);
    // No triangulation without new corners has less area: not the fan from any rim corner, nor
    // the zigzag strip across the saddle's two low sides.
    for (std::uint32_t apex = 0; apex < n; ++apex) {
        double fan_area = 0.0;
        for (std::uint32_t k = 1; k + 1 < n; ++k)
            fan_area += triangleArea(fan, loop, {apex, std::uint32_t((apex + k) % n), std::uint32_t((apex + k + 1) % n)});
        EXPECT_LE(area, fan_area + 1e-9) << "the fan from corner " << apex;
    }
    double strip = 0.0;
    for (std::uint32_t lo = 0, hi = std::uint32_t(n - 1); hi - lo >= 2;) {
        strip += triangleArea(fan, loop, {lo, std::uint32_t(lo + 1), hi});
        ++lo;
        if (hi - lo >= 2) strip += triangleArea(fan, loop, {lo, std::uint32_t(hi - 1), hi}), --hi;
    }
    EXPECT_LE(area, strip + 1e-9);
}

TEST(BoundaryLoops, CappedVolumeOfAnOpenShellIsItsEnclosedVolumeWhereverItLies) {
    for (const glm::dvec3& origin : {glm::dvec3(0.0), glm::dvec3(250.0, -40.0, 1000.0)}) {
        auto cleaned = cleanScan(openBox(origin, false));
        ASSERT_TRUE(cleaned) << cleaned.error();
        ASSERT_EQ(cleaned->components.size(), 1u);
        EXPECT_NEAR(cappedSignedVolume(cleaned->components[0]), 1.0, 1e-4);
        EXPECT_EQ(boundaryLoops(cleaned->components[0]).size(), 1u);
    }
    auto closed = horseshoeSheet();
    EXPECT_NEAR(cappedSignedVolume(closed), 0.0, 1e-9);  // a flat sheet and its cap enclose nothing
}

TEST(MeshCleanup, TurnsAnInwardOpenShellWithoutNormalsOutwardByItsCappedVolume) {
    auto cleaned = cleanScan(openBox({10.0, 20.0, 30.0}, true));
    ASSERT_TRUE(cleaned) << cleaned.error();
    ASSERT_EQ(cleaned->components.size(), 1u);
    EXPECT_EQ(cleaned->report.components_reversed, 1u);
    EXPECT_NEAR(cappedSignedVolume(cleaned->components[0]), 1.0, 1e-4);

    auto outward = cleanScan(openBox({10.0, 20.0, 30.0}, false));
    ASSERT_TRUE(outward);
    EXPECT_EQ(outward->report.components_reversed, 0u);
}
