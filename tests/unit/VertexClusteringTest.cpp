#include "opal/mesh/VertexClustering.h"
#include "Icosphere.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

using namespace opal;
using opal::test::icosphere;

namespace {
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
