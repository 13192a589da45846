// The repair's crossing test (plugins/dentine-robust/MeshIntersections.cpp) against CGAL's
// self_intersections, which it follows step for step with its corners read once: on meshes
// crumpled until their faces cross in every way two faces can (sharing an edge and folded flat
// onto each other, sharing a corner, apart), both must find the same pairs.
#include "MeshIntersections.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <random>
#include <set>
#include <utility>
#include <vector>

using namespace opal;
using namespace opal::dentine;

namespace {
std::set<std::pair<int, int>> normalized(const std::vector<FacePair>& pairs) {
    std::set<std::pair<int, int>> set;
    for (const auto& [f, g] : pairs) set.emplace(std::min(f.idx(), g.idx()), std::max(f.idx(), g.idx()));
    return set;
}

std::set<std::pair<int, int>> byCgal(const ToothMesh& mesh) {
    std::vector<FacePair> pairs;
    CGAL::Polygon_mesh_processing::self_intersections<CGAL::Sequential_tag>(
        faces(mesh), mesh, std::back_inserter(pairs),
        CGAL::parameters::geom_traits(CGAL::Exact_predicates_inexact_constructions_kernel()));
    return normalized(pairs);
}

// A sheet of n x n vertices a unit apart, two triangles a square, its vertices moved at random
// by up to `jitter` along each axis (and along z by `lift`).
ToothMesh crumpledSheet(int n, double jitter, double lift, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> move(-1.0, 1.0);
    ToothMesh mesh;
    std::vector<ToothMesh::VertexHandle> v;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            v.push_back(mesh.add_vertex({float(x + jitter * move(random)), float(y + jitter * move(random)), float(lift * move(random))}));
    for (int y = 0; y + 1 < n; ++y)
        for (int x = 0; x + 1 < n; ++x) {
            const auto a = v[y * n + x], b = v[y * n + x + 1], c = v[(y + 1) * n + x + 1], d = v[(y + 1) * n + x];
            mesh.add_face(a, b, c);
            mesh.add_face(a, c, d);
        }
    return mesh;
}
}  // namespace

TEST(MeshIntersections, FindsTheCrossingsCgalFindsOnCrumpledSheets) {
    std::size_t most = 0;
    // Small and large (the large ones are searched in two halves on two cores and a band
    // between them), from nearly flat to folded over and over.
    for (const auto& [n, jitter, lift] : {std::tuple{20, 0.3, 0.3}, std::tuple{20, 0.8, 0.2}, std::tuple{60, 0.6, 0.4},
                                          std::tuple{60, 1.2, 0.1}, std::tuple{60, 0.45, 0.0}})
        for (unsigned seed = 1; seed <= 2; ++seed) {
            const ToothMesh mesh = crumpledSheet(n, jitter, lift, seed);
            const auto expected = byCgal(mesh);
            EXPECT_EQ(normalized(selfIntersections(mesh)), expected) << n << " x " << n << ", jitter " << jitter << ", seed " << seed;
            most = std::max(most, expected.size());
        }
    EXPECT_GT(most, 100u);  // the sheets did cross
}

// The cases CGAL tells apart by the corners two faces share, one by one: two faces folded flat
// onto each other across their edge (they cross), folded flat away from each other (they do not),
// a degenerate face (a pair with itself), and faces that share only a corner, one poking through
// the other or not.
TEST(MeshIntersections, TellsTheWaysTwoFacesMeetAsCgalDoes) {
    {
        ToothMesh mesh;  // folded flat across the edge ab: c and d on the same side of it
        const auto a = mesh.add_vertex({0, 0, 0}), b = mesh.add_vertex({2, 0, 0}), c = mesh.add_vertex({1, 1, 0}),
                   d = mesh.add_vertex({1, 0.5f, 0});
        mesh.add_face(a, b, c);
        mesh.add_face(b, a, d);
        EXPECT_EQ(normalized(selfIntersections(mesh)), byCgal(mesh));
        EXPECT_EQ(byCgal(mesh).size(), 1u);
    }
    {
        ToothMesh mesh;  // flat, on either side of the edge: no crossing
        const auto a = mesh.add_vertex({0, 0, 0}), b = mesh.add_vertex({2, 0, 0}), c = mesh.add_vertex({1, 1, 0}),
                   d = mesh.add_vertex({1, -1, 0});
        mesh.add_face(a, b, c);
        mesh.add_face(b, a, d);
        EXPECT_EQ(normalized(selfIntersections(mesh)), byCgal(mesh));
        EXPECT_TRUE(byCgal(mesh).empty());
    }
    {
        ToothMesh mesh;  // a degenerate face beside a sound one
        const auto a = mesh.add_vertex({0, 0, 0}), b = mesh.add_vertex({2, 0, 0}), c = mesh.add_vertex({1, 0, 0}),
                   d = mesh.add_vertex({1, -1, 0});
        mesh.add_face(a, c, b);
        mesh.add_face(b, d, a);
        EXPECT_EQ(normalized(selfIntersections(mesh)), byCgal(mesh));
        EXPECT_EQ(byCgal(mesh).count({0, 0}), 1u);
    }
    for (const float depth : {-0.5f, 0.5f}) {
        ToothMesh mesh;  // sharing only v: the second pokes through the first, or stays above it
        const auto v = mesh.add_vertex({0, 0, 0}), a = mesh.add_vertex({2, -1, 0}), b = mesh.add_vertex({2, 1, 0});
        const auto c = mesh.add_vertex({1, -0.2f, depth}), d = mesh.add_vertex({1, 0.2f, 1});
        mesh.add_face(v, a, b);
        mesh.add_face(v, c, d);
        EXPECT_EQ(normalized(selfIntersections(mesh)), byCgal(mesh)) << "depth " << depth;
        EXPECT_EQ(byCgal(mesh).size(), depth < 0 ? 1u : 0u) << "depth " << depth;
    }
}
