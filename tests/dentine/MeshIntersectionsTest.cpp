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
            const std::vector<FacePair> found = selfIntersections(mesh);
            EXPECT_EQ(normalized(found), expected) << n << " x " << n << ", jitter " << jitter << ", seed " << seed;
            EXPECT_EQ(found.size(), expected.size()) << "each pair once";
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

// The faces around a vertex whose star lies flat around it, seen along its normal, meet only along
// their shared edges: their pairs are not tested. A star that goes twice around its vertex has
// every face turning the same way too, but faces of its two turns lie over one another; here the
// first face of each turn cross, and the crossing must be found as CGAL finds it.
TEST(MeshIntersections, FindsACrossingBetweenTheTwoTurnsOfAStarThatGoesTwiceAroundItsVertex) {
    ToothMesh mesh;
    const auto v = mesh.add_vertex({0, 0, 0});
    // Eight corners a quarter turn apart (twice around): the first turn flat, the second tilted
    // across it and farther out.
    const std::vector<ToothMesh::Point> corners = {{1, 0, 0},  {0, 1, 0},  {-1, 0, 0}, {0, -1, 0},
                                                   {2, 0, 1},  {0, 2, -1}, {-2, 0, 3}, {0, -2, 3}};
    std::vector<ToothMesh::VertexHandle> ring;
    for (const auto& p : corners) ring.push_back(mesh.add_vertex(p));
    for (std::size_t k = 0; k < ring.size(); ++k) ASSERT_TRUE(mesh.add_face(v, ring[k], ring[(k + 1) % ring.size()]).is_valid());
    ASSERT_FALSE(mesh.is_boundary(v));
    const auto expected = byCgal(mesh);
    EXPECT_EQ(expected.count({0, 4}), 1u) << "the first faces of the two turns cross";
    EXPECT_EQ(normalized(selfIntersections(mesh)), expected);
}

// A closed surface whose stars all lie flat (a finely divided sphere, its vertices jittered a
// little) has no crossings, and one dent pushed through its far side has those CGAL finds.
TEST(MeshIntersections, FindsWhatCgalFindsOnASphereWithADentPushedThroughIt) {
    std::mt19937 random(5);
    std::uniform_real_distribution<double> jitter(-0.002, 0.002);
    ToothMesh mesh;
    constexpr int kRings = 40, kSegments = 80;
    const double pi = std::acos(-1.0);
    std::vector<ToothMesh::VertexHandle> v;
    const auto north = mesh.add_vertex({0, 0, 1}), south = mesh.add_vertex({0, 0, -1});
    for (int r = 1; r < kRings; ++r)
        for (int s = 0; s < kSegments; ++s) {
            const double theta = pi * r / kRings, phi = 2.0 * pi * s / kSegments;
            v.push_back(mesh.add_vertex({float(std::sin(theta) * std::cos(phi) + jitter(random)),
                                         float(std::sin(theta) * std::sin(phi) + jitter(random)), float(std::cos(theta) + jitter(random))}));
        }
    auto at = [&](int r, int s) { return v[std::size_t((r - 1) * kSegments + (s + kSegments) % kSegments)]; };
    for (int s = 0; s < kSegments; ++s) {
        mesh.add_face(north, at(1, s), at(1, s + 1));
        mesh.add_face(south, at(kRings - 1, s + 1), at(kRings - 1, s));
        for (int r = 1; r + 1 < kRings; ++r) {
            mesh.add_face(at(r, s), at(r + 1, s), at(r + 1, s + 1));
            mesh.add_face(at(r, s), at(r + 1, s + 1), at(r, s + 1));
        }
    }
    EXPECT_TRUE(byCgal(mesh).empty());
    EXPECT_TRUE(selfIntersections(mesh).empty());
    // The north cap pushed down through the south one.
    for (const auto w : mesh.vertices()) {
        auto p = mesh.point(w);
        if (p[2] > 0.9f) p[2] -= 1.95f, mesh.set_point(w, p);
    }
    const auto expected = byCgal(mesh);
    EXPECT_GT(expected.size(), 20u);
    EXPECT_EQ(normalized(selfIntersections(mesh)), expected);
}

// Boxes are met on a grid of cells about twice a typical face: a face far larger than the others
// (a long sliver across the sheet, over hundreds of cells) is tested against every face instead,
// and its crossings, with the sheet and with another such sliver, are those CGAL finds.
TEST(MeshIntersections, FindsTheCrossingsOfLongSliversThroughASheet) {
    ToothMesh mesh = crumpledSheet(40, 0.3, 0.2, 3);
    auto sliver = [&](ToothMesh::Point a, ToothMesh::Point b, ToothMesh::Point c) {
        mesh.add_face(mesh.add_vertex(a), mesh.add_vertex(b), mesh.add_vertex(c));
    };
    sliver({-2, 5.5f, -3}, {42, 30.5f, 3}, {42, 30.7f, 3.2f});    // along the sheet, through it
    sliver({20.2f, -2, 2}, {20.4f, 42, -2}, {20.3f, 42, -1.8f});  // across it, and through the first
    sliver({3, 3, 5}, {35, 36, 5.5f}, {35, 36.2f, 5.6f});          // high above it: crosses nothing
    const auto expected = byCgal(mesh);
    std::size_t with_slivers = 0;
    for (const auto& [f, g] : expected) with_slivers += g >= int(mesh.n_faces()) - 3;
    EXPECT_GT(with_slivers, 4u);
    EXPECT_EQ(normalized(selfIntersections(mesh)), expected);
}
