#include "opal/mesh/VertexClustering.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

using namespace opal;

namespace {
// A unit sphere: an icosahedron split `levels` times, its vertices pushed onto the sphere;
// 20 * 4^levels triangles, counter-clockwise seen from outside.
IndexedTriangles icosphere(int levels) {
    const float p = (1.f + std::sqrt(5.f)) / 2.f;
    IndexedTriangles sphere;
    sphere.positions = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0}, {0, -1, p}, {0, 1, p},
                        {0, -1, -p}, {0, 1, -p}, {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
    for (auto& v : sphere.positions) v = glm::normalize(v);
    sphere.indices = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
                      3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> middle;
        auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            const auto key = std::minmax(a, b);
            const auto [it, inserted] = middle.emplace(key, static_cast<std::uint32_t>(sphere.positions.size()));
            if (inserted) sphere.positions.push_back(glm::normalize(sphere.positions[a] + sphere.positions[b]));
            return it->second;
        };
        std::vector<std::uint32_t> finer;
        for (std::size_t i = 0; i < sphere.indices.size(); i += 3) {
            const std::uint32_t a = sphere.indices[i], b = sphere.indices[i + 1], c = sphere.indices[i + 2];
            const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            finer.insert(finer.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        sphere.indices = std::move(finer);
    }
    return sphere;
}

// The volume enclosed, by the divergence theorem: positive for an outward winding.
double signedVolume(const IndexedTriangles& surface) {
    double volume = 0.0;
    for (std::size_t i = 0; i < surface.indices.size(); i += 3) {
        const glm::dvec3 a = surface.positions[surface.indices[i]], b = surface.positions[surface.indices[i + 1]],
                         c = surface.positions[surface.indices[i + 2]];
        volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return volume;
}
}  // namespace

TEST(VertexClustering, CoarsensASphereToAboutTheBudgetAndKeepsItsShape) {
    const IndexedTriangles sphere = icosphere(6);  // 81,920 triangles
    ASSERT_EQ(sphere.triangleCount(), 81920u);
    const std::size_t budget = 8000;
    const double cell = clusterCellSizeForBudget(sphere, budget);
    // Area 4 pi (a little less for the polyhedron): h = sqrt(2 * 4 pi / 8000).
    EXPECT_NEAR(cell, std::sqrt(8.0 * M_PI / 8000.0), 0.001);
    const IndexedTriangles coarse = clusterVertices(sphere, cell);
    EXPECT_GT(coarse.triangleCount(), budget / 3);
    EXPECT_LT(coarse.triangleCount(), budget * 2);
    // Each representative solves its cell's quadric: close to the sphere, far closer than the
    // sqrt(3) h that the cell bounds it by.
    for (const glm::vec3& p : coarse.positions) EXPECT_NEAR(glm::length(p), 1.0, 0.1 * cell);
    // The winding survives (positive volume) and so does the enclosed volume, to a fraction of
    // a cell's depth over the surface.
    const double sphere_volume = 4.0 / 3.0 * M_PI;
    EXPECT_NEAR(signedVolume(coarse), signedVolume(sphere), 0.02 * sphere_volume);
    EXPECT_NEAR(signedVolume(coarse), sphere_volume, 0.03 * sphere_volume);
}

TEST(VertexClustering, EveryPointMovesByLessThanItsCellsDiagonal) {
    const IndexedTriangles sphere = icosphere(4);
    for (const double cell : {0.05, 0.2, 0.6}) {
        const IndexedTriangles coarse = clusterVertices(sphere, cell);
        ASSERT_GT(coarse.triangleCount(), 0u);
        // Every output vertex stands for some input vertices within the diagonal of its cell.
        for (const glm::vec3& p : coarse.positions) {
            double nearest = 1e9;
            for (const glm::vec3& q : sphere.positions) nearest = std::min(nearest, double(glm::distance(p, q)));
            EXPECT_LE(nearest, std::sqrt(3.0) * cell + 1e-6) << "cell " << cell;
        }
        // Coarser cells, fewer triangles; a cell smaller than every edge keeps them all.
        EXPECT_LT(coarse.triangleCount(), sphere.triangleCount());
    }
    EXPECT_EQ(clusterVertices(sphere, 0.001).triangleCount(), sphere.triangleCount());
}

TEST(VertexClustering, NormalsPointOutOfAClosedSurface) {
    const IndexedTriangles coarse = clusterVertices(icosphere(5), 0.1);
    const std::vector<glm::vec3> normals = vertexNormals(coarse);
    ASSERT_EQ(normals.size(), coarse.positions.size());
    for (std::size_t v = 0; v < normals.size(); ++v) {
        EXPECT_NEAR(glm::length(normals[v]), 1.0, 1e-5);
        EXPECT_GT(glm::dot(normals[v], glm::normalize(coarse.positions[v])), 0.9);
    }
}

TEST(VertexClustering, LeavesDegenerateInputAlone) {
    IndexedTriangles empty;
    EXPECT_EQ(clusterVertices(empty, 0.1).triangleCount(), 0u);
    const IndexedTriangles sphere = icosphere(1);
    EXPECT_EQ(clusterVertices(sphere, 0.0).triangleCount(), sphere.triangleCount());  // no cell size: as it is
    // One cell holding everything: nothing is left to draw.
    EXPECT_EQ(clusterVertices(sphere, 10.0).triangleCount(), 0u);
}
