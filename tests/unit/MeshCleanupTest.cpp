#include "opal/mesh/MeshCleanup.h"
#include "opal/mesh/MeshGeometry.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

using namespace opal;

namespace {
// A closed unit cube, twelve triangles wound outward, at an offset.
void addCube(TriangleSoup& soup, glm::dvec3 origin, double size, bool inward = false) {
    const auto base = static_cast<std::uint32_t>(soup.positions.size());
    for (int i = 0; i < 8; ++i)
        soup.positions.push_back({static_cast<float>(origin.x + size * (i & 1)), static_cast<float>(origin.y + size * ((i >> 1) & 1)),
                                  static_cast<float>(origin.z + size * ((i >> 2) & 1))});
    const std::uint32_t faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    for (const auto& f : faces)
        soup.triangles.push_back(inward ? std::array<std::uint32_t, 3>{base + f[0], base + f[2], base + f[1]}
                                        : std::array<std::uint32_t, 3>{base + f[0], base + f[1], base + f[2]});
}

double signedVolume(const ToothMesh& mesh) {
    double volume = 0.0;
    for (const auto f : mesh.faces()) {
        auto fv = mesh.cfv_iter(f);
        const glm::dvec3 a = toGlm(mesh.point(*fv)), b = toGlm(mesh.point(*++fv)), c = toGlm(mesh.point(*++fv));
        volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return volume;
}
}  // namespace

TEST(MeshCleanup, WeldsTheCornersOfATriangleSoup) {
    // A cube as an STL stores it: three fresh corners per triangle.
    TriangleSoup indexed;
    addCube(indexed, {0, 0, 0}, 1.0);
    TriangleSoup soup;
    for (const auto& t : indexed.triangles) {
        const auto base = static_cast<std::uint32_t>(soup.positions.size());
        for (auto i : t) soup.positions.push_back(indexed.positions[i]);
        soup.triangles.push_back({base, base + 1, base + 2});
    }
    auto cleaned = cleanScan(soup);
    ASSERT_TRUE(cleaned) << cleaned.error();
    ASSERT_EQ(cleaned->components.size(), 1u);
    EXPECT_EQ(cleaned->components[0].n_vertices(), 8u);
    EXPECT_EQ(cleaned->report.vertices_welded, 36u - 8u);
    EXPECT_NEAR(signedVolume(cleaned->components[0]), 1.0, 1e-6);
}

TEST(MeshCleanup, SplitsComponentsDropsIslandsAndDegenerateFaces) {
    TriangleSoup soup;
    addCube(soup, {0, 0, 0}, 10.0);
    addCube(soup, {20, 0, 0}, 8.0);
    // A speck of scanner debris.
    addCube(soup, {40, 0, 0}, 0.1);
    // A degenerate face (all corners on a line) and a collapsed one.
    const auto base = static_cast<std::uint32_t>(soup.positions.size());
    soup.positions.push_back({0, 50, 0});
    soup.positions.push_back({1, 50, 0});
    soup.positions.push_back({2, 50, 0});
    soup.triangles.push_back({base, base + 1, base + 2});
    soup.triangles.push_back({base, base, base + 1});
    CleanupOptions options;
    options.min_island_fraction = 0.0;
    auto kept_all = cleanScan(soup, options);
    ASSERT_TRUE(kept_all) << kept_all.error();
    EXPECT_EQ(kept_all->components.size(), 3u);
    EXPECT_EQ(kept_all->report.degenerate_faces_removed, 2u);

    // Every part has 12 faces here, so a fraction above 1 makes both smaller cubes islands.
    options.min_island_fraction = 1.01;  // everything smaller than the largest part goes
    auto only_largest = cleanScan(soup, options);
    ASSERT_TRUE(only_largest) << only_largest.error();
    ASSERT_EQ(only_largest->components.size(), 1u);
    EXPECT_EQ(only_largest->report.islands_removed, 2u);
    EXPECT_EQ(only_largest->report.island_faces_removed, 24u);
    EXPECT_NEAR(boundingBox(only_largest->components[0]).extent().x, 10.0, 1e-6) << "the largest part is kept";
}

TEST(MeshCleanup, TurnsAnInsideOutClosedPartOutward) {
    TriangleSoup soup;
    addCube(soup, {0, 0, 0}, 2.0, /*inward=*/true);
    auto cleaned = cleanScan(soup);
    ASSERT_TRUE(cleaned) << cleaned.error();
    EXPECT_EQ(cleaned->report.components_reversed, 1u);
    EXPECT_NEAR(signedVolume(cleaned->components[0]), 8.0, 1e-5);
    // Normals point away from the centre.
    const ToothMesh& mesh = cleaned->components[0];
    for (const auto v : mesh.vertices()) {
        const glm::dvec3 outward = toGlm(mesh.point(v)) - glm::dvec3(1.0);
        EXPECT_GT(glm::dot(outward, toGlm(mesh.normal(v))), 0.0);
    }
}

TEST(MeshCleanup, RefusesNonFiniteCoordinatesAndEmptyInput) {
    TriangleSoup soup;
    addCube(soup, {0, 0, 0}, 1.0);
    soup.positions[3][1] = std::numeric_limits<float>::quiet_NaN();
    soup.positions[5][2] = std::numeric_limits<float>::infinity();
    auto cleaned = cleanScan(soup);
    ASSERT_FALSE(cleaned);
    EXPECT_EQ(cleaned.error(), "2 of 8 vertices have NaN or infinite coordinates");
    EXPECT_EQ(cleanScan(TriangleSoup{}).error(), "the file contains no faces");
}

TEST(MeshCleanup, DropsNonManifoldFacesAndReportsThem) {
    TriangleSoup soup;
    addCube(soup, {0, 0, 0}, 1.0);
    // A third face on the edge (0,1) with the same orientation as an existing one: an edge
    // with three faces cannot be a manifold.
    soup.positions.push_back({0.5f, -1.f, 0.f});
    soup.triangles.push_back({0, 1, 8});
    soup.triangles.push_back({0, 1, 8});
    auto cleaned = cleanScan(soup);
    ASSERT_TRUE(cleaned) << cleaned.error();
    EXPECT_GE(cleaned->report.non_manifold_faces_removed, 1u);
    EXPECT_NE(cleaned->report.summary().find("non-manifold"), std::string::npos);
}

// Two fans of faces that meet at one vertex (an open sheet's cut edge touching itself, as on a
// merged intraoral arch): the vertex is split, one per fan, so that every vertex of the surface
// is a manifold one and no check takes the two fans for faces that cross.
TEST(MeshCleanup, SplitsAVertexWhereTwoFansOfFacesMeet) {
    TriangleSoup soup;
    // Two squares of two triangles each, sharing only their corner at the origin.
    soup.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 0, 0}, {-1, -1, 0}, {0, -1, 0}};
    soup.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 4, 5}, {0, 5, 6}};
    auto cleaned = cleanScan(soup);
    ASSERT_TRUE(cleaned) << cleaned.error();
    ASSERT_EQ(cleaned->components.size(), 1u) << "one part: its pieces touched";
    const ToothMesh& mesh = cleaned->components.front();
    EXPECT_EQ(mesh.n_faces(), 4u);
    EXPECT_EQ(mesh.n_vertices(), 8u) << "the shared corner, once per fan";
    for (const auto v : mesh.vertices()) EXPECT_TRUE(mesh.is_manifold(v)) << "vertex " << v.idx();
    EXPECT_EQ(cleaned->report.bowtie_vertices_split, 1u);
    EXPECT_NE(cleaned->report.summary().find("split 1 vertices where parts of the surface touched at a point"), std::string::npos);
    // A closed cube has none to split.
    TriangleSoup cube;
    addCube(cube, {0, 0, 0}, 1.0);
    auto closed = cleanScan(cube);
    ASSERT_TRUE(closed);
    EXPECT_EQ(closed->report.bowtie_vertices_split, 0u);
    EXPECT_EQ(closed->components.front().n_vertices(), 8u);
}
