#include "opal/mesh/PatchedTriangleBvh.h"
#include "opal/mesh/TriangleBvh.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>

using namespace opal;

namespace {
// Small triangles scattered through a box, as a scan's triangles are through its bounding box,
// and larger slivers among them.
std::vector<TriangleBvh::Triangle> scatteredTriangles(std::mt19937& random, int count) {
    std::uniform_real_distribution<double> in_box(-10.0, 10.0), offset(-0.4, 0.4), sliver(-3.0, 3.0);
    std::vector<TriangleBvh::Triangle> triangles;
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 a(in_box(random), in_box(random), in_box(random));
        auto near = [&](double scale) { return a + scale * glm::dvec3(offset(random), offset(random), offset(random)); };
        triangles.push_back({a, near(i % 10 == 0 ? 8.0 : 1.0), near(1.0)});
    }
    triangles.push_back({glm::dvec3(1.0), glm::dvec3(1.0), glm::dvec3(1.0)});  // degenerate: a point
    return triangles;
}

double bruteForceSquaredDistance(const std::vector<TriangleBvh::Triangle>& triangles, const glm::dvec3& p) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : triangles) {
        const glm::dvec3 q = closestPointOnTriangle(p, t[0], t[1], t[2]);
        best = std::min(best, glm::dot(q - p, q - p));
    }
    return best;
}

// Where the ray first meets a triangle within `farthest`, of every triangle, by a test on its
// plane and its edges (u, v, 1 - u - v >= 0) other than the hierarchy's.
std::optional<double> bruteForceFirstHit(const std::vector<TriangleBvh::Triangle>& triangles, const glm::dvec3& origin,
                                         const glm::dvec3& direction, double farthest) {
    std::optional<double> first;
    for (const auto& t : triangles) {
        const glm::dvec3 n = glm::cross(t[1] - t[0], t[2] - t[0]);
        const double along = glm::dot(n, direction);
        if (std::abs(along) < 1e-300) continue;
        const double distance = glm::dot(n, t[0] - origin) / along;
        if (distance < 0.0 || distance > farthest) continue;
        const glm::dvec3 x = origin + distance * direction;
        const double area2 = glm::dot(n, n);
        const double u = glm::dot(glm::cross(t[2] - t[1], x - t[1]), n) / area2;
        const double v = glm::dot(glm::cross(t[0] - t[2], x - t[2]), n) / area2;
        if (u < 0.0 || v < 0.0 || u + v > 1.0) continue;
        if (!first || distance < *first) first = distance;
    }
    return first;
}
}  // namespace

TEST(TriangleBvh, TheClosestPointOfATriangleIsOnItAndNoSampleOfItIsNearer) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coordinate(-2.0, 2.0), unit(0.0, 1.0);
    for (int trial = 0; trial < 200; ++trial) {
        const glm::dvec3 a(coordinate(random), coordinate(random), coordinate(random)),
            b(coordinate(random), coordinate(random), coordinate(random)), c(coordinate(random), coordinate(random), coordinate(random));
        const glm::dvec3 p(coordinate(random), coordinate(random), coordinate(random));
        const glm::dvec3 q = closestPointOnTriangle(p, a, b, c);
        // On the triangle: barycentric coordinates in [0, 1] that give q back.
        const glm::dvec3 n = glm::cross(b - a, c - a);
        const double area2 = glm::dot(n, n);
        const double u = glm::dot(glm::cross(c - b, q - b), n) / area2, v = glm::dot(glm::cross(a - c, q - c), n) / area2;
        EXPECT_GE(u, -1e-9);
        EXPECT_GE(v, -1e-9);
        EXPECT_GE(1.0 - u - v, -1e-9);
        EXPECT_LT(glm::length(u * a + v * b + (1.0 - u - v) * c - q), 1e-9);
        for (int sample = 0; sample < 200; ++sample) {
            double s = unit(random), t = unit(random);
            if (s + t > 1.0) s = 1.0 - s, t = 1.0 - t;
            const glm::dvec3 x = a + s * (b - a) + t * (c - a);
            ASSERT_LE(glm::length(q - p), glm::length(x - p) + 1e-12);
        }
    }
}

TEST(TriangleBvh, FindsWhatSearchingEveryTriangleFinds) {
    std::mt19937 random(11);
    const auto triangles = scatteredTriangles(random, 3000);
    const TriangleBvh bvh(triangles);
    ASSERT_EQ(bvh.size(), triangles.size());
    std::uniform_real_distribution<double> around(-12.0, 12.0), radius(0.0, 1.5);
    std::uniform_int_distribution<std::size_t> any(0, triangles.size() - 1);
    int within = 0;
    for (int query = 0; query < 500; ++query) {
        const glm::dvec3 p(around(random), around(random), around(random));
        const double truth = bruteForceSquaredDistance(triangles, p);
        const TriangleBvh::Closest found = bvh.closest(p);
        ASSERT_GE(found.triangle, 0);
        EXPECT_NEAR(found.squared_distance, truth, 1e-12 * (1.0 + truth));
        EXPECT_NEAR(glm::dot(found.point - p, found.point - p), found.squared_distance, 1e-9);
        const auto& t = triangles[std::size_t(found.triangle)];
        const glm::dvec3 on = closestPointOnTriangle(p, t[0], t[1], t[2]);
        EXPECT_LT(glm::length(on - found.point), 1e-9) << "the triangle named is the one the point is on";
        // A bound from some point of the surface (here a corner of any triangle) gives the same.
        const glm::dvec3 corner = triangles[any(random)][0];
        const TriangleBvh::Closest bounded = bvh.closest(p, glm::dot(corner - p, corner - p) * (1.0 + 1e-12) + 1e-12);
        EXPECT_NEAR(bounded.squared_distance, truth, 1e-12 * (1.0 + truth));
        // A bound below the distance finds nothing.
        EXPECT_EQ(bvh.closest(p, 0.5 * truth).triangle, -1);
        // Within a radius: the closest point if it lies within, else none.
        const double r = radius(random);
        EXPECT_EQ(bvh.closest(p, r * r).triangle >= 0, truth < r * r) << "r " << r << ", distance " << std::sqrt(truth);
        within += truth < r * r;
    }
    EXPECT_GT(within, 50);   // both answers were asked for
    EXPECT_LT(within, 450);
}

// The search measures its boxes in floats: far from the origin (a scan in a scanner's frame, two
// metres off) a float's step is a tenth of a micrometre, as much as a query point near a surface
// lies from it. The answers must still be those of every triangle searched in doubles.
TEST(TriangleBvh, FarFromTheOriginPointsAHairAboveTheTrianglesFindWhatSearchingEveryTriangleFinds) {
    std::mt19937 random(17);
    const glm::dvec3 far_away(2000.0, -1500.0, 1800.0);
    // Flat in z, as much of a scan's occlusal surface nearly is along some axis: a point a hair
    // above such a triangle lies a hair outside its box, where a box rounded to the nearest
    // float instead of outwards would be missed.
    auto triangles = scatteredTriangles(random, 2000);
    for (auto& t : triangles) {
        for (auto& corner : t) corner.z = t[0].z;
        for (auto& corner : t) corner += far_away;
    }
    const TriangleBvh bvh(triangles);
    std::uniform_int_distribution<std::size_t> any(0, triangles.size() - 2);
    std::uniform_real_distribution<double> unit(0.0, 1.0), hair(1e-7, 1e-4);
    for (int query = 0; query < 500; ++query) {
        // A point just off a triangle's face, on either side.
        const auto& t = triangles[any(random)];
        double s = unit(random), u = unit(random);
        if (s + u > 1.0) s = 1.0 - s, u = 1.0 - u;
        const glm::dvec3 normal = glm::normalize(glm::cross(t[1] - t[0], t[2] - t[0]));
        const double side = query % 2 ? 1.0 : -1.0, height = hair(random);
        const glm::dvec3 p = t[0] + s * (t[1] - t[0]) + u * (t[2] - t[0]) + side * height * normal;
        // A ray back towards the triangle meets it (or one nearer) no farther than the hair.
        const std::optional<double> hit = bvh.firstHit(p, -side * normal, 1.0);
        ASSERT_TRUE(hit.has_value()) << "query " << query;
        EXPECT_LE(*hit, height * (1.0 + 1e-6) + 1e-12) << "query " << query;
        const double truth = bruteForceSquaredDistance(triangles, p);
        EXPECT_EQ(bvh.closest(p).squared_distance, truth) << "query " << query;
        // Within a radius a little over and a little under the distance.
        const double d = std::sqrt(truth);
        EXPECT_GE(bvh.closest(p, (1.001 * d) * (1.001 * d)).triangle, 0) << "query " << query;
        EXPECT_EQ(bvh.closest(p, (0.999 * d) * (0.999 * d)).triangle, -1) << "query " << query;
    }
}

// With a tolerance, the point found lies on a triangle, no triangle lies nearer than that
// fraction short of it, and whether any lies within the bound is answered as without one; over
// a furrow's two walls, where many triangles lie at nearly the same distance from a point at its
// bottom, and over scattered triangles.
TEST(TriangleBvh, WithAToleranceNoTriangleLiesNearerThanItsShareOfTheDistanceFound) {
    std::vector<TriangleBvh::Triangle> triangles;
    constexpr int kGrid = 60;
    auto wall = [&](int i, int j) {  // a V-shaped furrow along y, its walls at 45°
        const double x = -3.0 + 6.0 * i / kGrid, y = -3.0 + 6.0 * j / kGrid;
        return glm::dvec3(x, y, std::abs(x) + 0.05 * std::sin(3.0 * y));
    };
    for (int i = 0; i < kGrid; ++i)
        for (int j = 0; j < kGrid; ++j) {
            triangles.push_back({wall(i, j), wall(i + 1, j), wall(i + 1, j + 1)});
            triangles.push_back({wall(i, j), wall(i + 1, j + 1), wall(i, j + 1)});
        }
    std::mt19937 random(31);
    const auto scattered = scatteredTriangles(random, 1500);
    triangles.insert(triangles.end(), scattered.begin(), scattered.end());
    const PatchedTriangleBvh bvh(triangles);
    std::uniform_real_distribution<double> across(-1.0, 1.0), up(0.2, 2.0);
    for (int query = 0; query < 400; ++query) {
        const glm::dvec3 p(0.3 * across(random), 2.0 * across(random), up(random));
        const double truth = bruteForceSquaredDistance(triangles, p);
        for (const double tolerance : {0.01, 0.1}) {
            const TriangleBvh::Closest found = bvh.closest(p, std::numeric_limits<double>::infinity(), tolerance);
            ASSERT_GE(found.triangle, 0) << "query " << query;
            const auto& t = triangles[std::size_t(found.triangle)];
            const glm::dvec3 on = closestPointOnTriangle(p, t[0], t[1], t[2]);
            EXPECT_EQ(found.point, on) << "query " << query;
            EXPECT_GE(found.squared_distance, truth) << "query " << query;
            EXPECT_LE((1.0 - tolerance) * (1.0 - tolerance) * found.squared_distance, truth) << "query " << query;
            const double d = std::sqrt(truth);
            EXPECT_GE(bvh.closest(p, (1.001 * d) * (1.001 * d), tolerance).triangle, 0) << "query " << query;
            EXPECT_EQ(bvh.closest(p, (0.999 * d) * (0.999 * d), tolerance).triangle, -1) << "query " << query;
        }
    }
}

// A scan's surface is gently curved at the scale of most subtrees, and each subtree is bounded
// between two planes across its triangles' mean normal as well as by its box: a point hovering
// over it is ruled out by the planes long before by the box. Over a wavy sheet far from the
// origin (where the planes' heights, measured in floats, are coarsest), at heights from a hair to
// a few waves, and again after a bump was pushed up out of it (its triangles replaced: the planes
// of the hierarchy built before still bound the others), the answers are those of every triangle.
TEST(TriangleBvh, OverAWavySurfaceFarFromTheOriginItFindsWhatSearchingEveryTriangleFinds) {
    const glm::dvec3 far_away(2000.0, -1500.0, 1800.0);
    constexpr int kGrid = 100;
    auto point = [&](int i, int j, double lift) {
        const double x = -10.0 + 20.0 * i / kGrid, y = -10.0 + 20.0 * j / kGrid;
        return far_away + glm::dvec3(x, y, 0.3 * std::sin(x) * std::cos(0.7 * y) + lift);
    };
    auto bump = [](int i, int j) {
        const double r2 = double((i - 30) * (i - 30) + (j - 60) * (j - 60));
        return r2 < 100.0 ? 1.5 * (1.0 - r2 / 100.0) : 0.0;
    };
    std::vector<TriangleBvh::Triangle> triangles;
    for (int i = 0; i < kGrid; ++i)
        for (int j = 0; j < kGrid; ++j) {
            triangles.push_back({point(i, j, 0.0), point(i + 1, j, 0.0), point(i + 1, j + 1, 0.0)});
            triangles.push_back({point(i, j, 0.0), point(i + 1, j + 1, 0.0), point(i, j + 1, 0.0)});
        }
    PatchedTriangleBvh bvh(triangles);
    std::mt19937 random(23);
    std::uniform_int_distribution<std::size_t> any(0, triangles.size() - 1);
    std::uniform_real_distribution<double> unit(0.0, 1.0), exponent(-6.0, 0.5);
    auto askAround = [&](const std::vector<std::size_t>& near) {
        for (int query = 0; query < 300; ++query) {
            const auto& t = triangles[near[std::size_t(query) % near.size()]];
            double s = unit(random), u = unit(random);
            if (s + u > 1.0) s = 1.0 - s, u = 1.0 - u;
            const glm::dvec3 normal = glm::normalize(glm::cross(t[1] - t[0], t[2] - t[0]));
            const double height = (query % 2 ? 1.0 : -1.0) * std::pow(10.0, exponent(random));
            const glm::dvec3 p = t[0] + s * (t[1] - t[0]) + u * (t[2] - t[0]) + height * normal;
            const double truth = bruteForceSquaredDistance(triangles, p);
            ASSERT_EQ(bvh.closest(p).squared_distance, truth) << "query " << query;
            const double d = std::sqrt(truth);
            EXPECT_GE(bvh.closest(p, (1.001 * d) * (1.001 * d)).triangle, 0) << "query " << query;
            EXPECT_EQ(bvh.closest(p, (0.999 * d) * (0.999 * d)).triangle, -1) << "query " << query;
        }
    };
    std::vector<std::size_t> all(triangles.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    askAround(all);
    std::vector<std::pair<int, TriangleBvh::Triangle>> moved;
    std::vector<std::size_t> bumped;
    for (int i = 0; i < kGrid; ++i)
        for (int j = 0; j < kGrid; ++j) {
            if (bump(i, j) == 0.0 && bump(i + 1, j + 1) == 0.0 && bump(i + 1, j) == 0.0 && bump(i, j + 1) == 0.0) continue;
            const std::size_t first = std::size_t(2 * (i * kGrid + j));
            triangles[first] = {point(i, j, bump(i, j)), point(i + 1, j, bump(i + 1, j)), point(i + 1, j + 1, bump(i + 1, j + 1))};
            triangles[first + 1] = {point(i, j, bump(i, j)), point(i + 1, j + 1, bump(i + 1, j + 1)), point(i, j + 1, bump(i, j + 1))};
            for (const std::size_t k : {first, first + 1}) moved.emplace_back(int(k), triangles[k]), bumped.push_back(k);
        }
    ASSERT_GT(moved.size(), 500u);
    bvh = bvh.replaced(moved);
    ASSERT_EQ(bvh.replacedCount(), moved.size());
    askAround(bumped);
}

TEST(TriangleBvh, ARayMeetsFirstTheTriangleThatSearchingEveryTriangleFindsFirst) {
    std::mt19937 random(13);
    const auto triangles = scatteredTriangles(random, 3000);
    const TriangleBvh bvh(triangles);
    std::uniform_real_distribution<double> around(-12.0, 12.0), axis(-1.0, 1.0), reach(1.0, 30.0);
    int hits = 0;
    for (int query = 0; query < 500; ++query) {
        const glm::dvec3 origin(around(random), around(random), around(random));
        // Every other ray aimed at some triangle's centre, so that many meet one.
        const auto& aim = triangles[std::size_t(query * 7) % triangles.size()];
        const glm::dvec3 direction = query % 2 ? glm::normalize((aim[0] + aim[1] + aim[2]) / 3.0 - origin)
                                               : glm::normalize(glm::dvec3(axis(random), axis(random), axis(random)));
        const double farthest = reach(random);
        const std::optional<double> truth = bruteForceFirstHit(triangles, origin, direction, farthest);
        const std::optional<double> found = bvh.firstHit(origin, direction, farthest);
        ASSERT_EQ(found.has_value(), truth.has_value()) << "query " << query;
        if (truth) {
            EXPECT_NEAR(*found, *truth, 1e-9);
            ++hits;
        }
    }
    EXPECT_GT(hits, 100);  // both answers were asked for
    EXPECT_LT(hits, 450);
}

TEST(TriangleBvh, AnEmptySetHasNothingNear) {
    const TriangleBvh bvh({});
    EXPECT_EQ(bvh.closest(glm::dvec3(0.0)).triangle, -1);
    EXPECT_EQ(bvh.closest(glm::dvec3(0.0), 1.0).triangle, -1);
}

namespace {
// The surface of the box [low, high], each face split into an n x n grid of squares and those
// into triangles (enough of them for a hierarchy of several levels), wound counter-clockwise seen
// from outside, or from inside when `inside_out`.
std::vector<TriangleBvh::Triangle> boxSurface(const glm::dvec3& low, const glm::dvec3& high, int n, bool inside_out = false) {
    std::vector<TriangleBvh::Triangle> triangles;
    const glm::dvec3 centre = 0.5 * (low + high);
    for (int axis = 0; axis < 3; ++axis)
        for (const double side : {0.0, 1.0}) {
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            auto at = [&](int i, int j) {
                glm::dvec3 p;
                p[axis] = side == 0.0 ? low[axis] : high[axis];
                p[u] = low[u] + (high[u] - low[u]) * i / n;
                p[v] = low[v] + (high[v] - low[v]) * j / n;
                return p;
            };
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j)
                    for (TriangleBvh::Triangle t : {TriangleBvh::Triangle{at(i, j), at(i + 1, j), at(i + 1, j + 1)},
                                                    TriangleBvh::Triangle{at(i, j), at(i + 1, j + 1), at(i, j + 1)}}) {
                        const bool outward = glm::dot(glm::cross(t[1] - t[0], t[2] - t[0]), t[0] - centre) > 0.0;
                        if (outward == inside_out) std::swap(t[1], t[2]);
                        triangles.push_back(t);
                    }
        }
    return triangles;
}
}  // namespace

TEST(TriangleBvh, ARaysSignedCrossingsAreTheWindingNumberOfAClosedSurface) {
    // Two boxes that overlap, as a scan's sheets that pass through each other do, and a small box
    // turned inside out inside the first, as a pocket of a scan turned inside out.
    std::vector<TriangleBvh::Triangle> surface = boxSurface({0, 0, 0}, {2, 2, 2}, 4);
    for (const auto& t : boxSurface({1, 1, 1}, {3, 3, 3}, 4)) surface.push_back(t);
    for (const auto& t : boxSurface({0.2, 0.2, 0.2}, {0.6, 0.6, 0.6}, 2, /*inside_out=*/true)) surface.push_back(t);
    const TriangleBvh bvh(surface);
    const glm::dvec3 directions[] = {glm::normalize(glm::dvec3(0.5377, 0.8163, 0.2108)),
                                     glm::normalize(glm::dvec3(-0.7071, 0.3162, -0.6325)),
                                     glm::normalize(glm::dvec3(0.3119, -0.5923, 0.7428))};
    for (const glm::dvec3& d : directions) {
        EXPECT_EQ(bvh.signedCrossings({0.9, 1.7, 0.8}, d), 1) << "in the first box only";
        EXPECT_EQ(bvh.signedCrossings({2.5, 2.2, 2.7}, d), 1) << "in the second box only";
        EXPECT_EQ(bvh.signedCrossings({1.5, 1.4, 1.6}, d), 2) << "where the boxes overlap";
        EXPECT_EQ(bvh.signedCrossings({0.4, 0.35, 0.45}, d), 0) << "in the pocket turned inside out";
        EXPECT_EQ(bvh.signedCrossings({-0.5, 1.0, 1.0}, d), 0) << "outside";
        EXPECT_EQ(bvh.signedCrossings({2.5, 0.5, 0.5}, d), 0) << "outside, beside both";
    }
}

// More triangles than one core builds alone (the root's halves are built side by side), a tenth
// of them then moved as an edit moves a scan's vertices, then another tenth, some of them moved
// again, as the next edit does: the patched hierarchy finds what searching every triangle as it
// is finds, for points and for rays, near the moved triangles and anywhere.
TEST(PatchedTriangleBvh, AfterEditsItFindsWhatSearchingEveryTriangleAsItIsFinds) {
    std::mt19937 random(17);
    auto triangles = scatteredTriangles(random, 12000);
    PatchedTriangleBvh bvh(triangles);
    std::uniform_real_distribution<double> shift(-3.0, 3.0), around(-12.0, 12.0), axis(-1.0, 1.0);
    auto edit = [&](std::size_t first, std::size_t step) {
        std::vector<std::pair<int, TriangleBvh::Triangle>> moved;
        for (std::size_t i = first; i < triangles.size(); i += step) {
            const glm::dvec3 by(shift(random), shift(random), shift(random));
            for (glm::dvec3& corner : triangles[i]) corner += by;
            moved.emplace_back(int(i), triangles[i]);
        }
        bvh = bvh.replaced(moved);
    };
    int hits = 0;  // of the rays: both answers are asked for
    auto expectAsEveryTriangle = [&](std::size_t step) {
        for (int query = 0; query < 300; ++query) {
            // Half the points next to a moved triangle, where it was not before.
            const auto& near_moved = triangles[std::size_t(query) * step % triangles.size()];
            const glm::dvec3 p = query % 2 ? near_moved[0] + glm::dvec3(0.05, -0.03, 0.02)
                                           : glm::dvec3(around(random), around(random), around(random));
            const double truth = bruteForceSquaredDistance(triangles, p);
            const TriangleBvh::Closest found = bvh.closest(p);
            ASSERT_GE(found.triangle, 0);
            EXPECT_EQ(found.squared_distance, truth) << "query " << query;
            const auto& t = triangles[std::size_t(found.triangle)];
            const glm::dvec3 q = closestPointOnTriangle(p, t[0], t[1], t[2]);
            EXPECT_EQ(glm::dot(q - p, q - p), truth) << "the triangle found is one that close";
            // Rays from the point, every other one aimed at the moved triangle's centre.
            const glm::dvec3 centre = (near_moved[0] + near_moved[1] + near_moved[2]) / 3.0;
            const glm::dvec3 direction = query % 2 ? glm::normalize(glm::dvec3(axis(random), axis(random), axis(random)))
                                                   : glm::normalize(centre - p);
            const std::optional<double> first_truth = bruteForceFirstHit(triangles, p, direction, 40.0);
            const std::optional<double> hit = bvh.firstHit(p, direction, 40.0);
            ASSERT_EQ(hit.has_value(), first_truth.has_value()) << "query " << query;
            if (hit) {
                EXPECT_NEAR(*hit, *first_truth, 1e-9) << "query " << query;
                ++hits;
            }
        }
    };
    edit(0, 10);
    EXPECT_EQ(bvh.replacedCount(), 1201u);
    expectAsEveryTriangle(10);
    edit(5, 20);  // half of them new, half moved again
    EXPECT_EQ(bvh.replacedCount(), 1801u);
    expectAsEveryTriangle(20);
    EXPECT_GT(hits, 150);
    EXPECT_LT(hits, 550);
}

// A box's surface of which one side moved out, then five of its six sides moved by an edit, more
// than a quarter of its triangles: built anew (nothing left patched), with the answers of the
// triangles as they are.
TEST(PatchedTriangleBvh, ARaysSignedCrossingsFollowTheReplacedTrianglesAndManyReplacedAreBuiltAnew) {
    // 1200 triangles, 200 to a side.
    std::vector<TriangleBvh::Triangle> surface = boxSurface({0, 0, 0}, {2, 2, 2}, 10);
    PatchedTriangleBvh bvh(surface);
    const glm::dvec3 d = glm::normalize(glm::dvec3(0.5377, 0.8163, 0.2108));
    const glm::dvec3 beyond_the_side(2.5, 1.0, 1.0);
    EXPECT_EQ(bvh.signedCrossings(beyond_the_side, d), 0);
    // The side at x = 2 pushed out to x = 3, its neighbours' edges stretched: a box [0, 3] x [0, 2]².
    auto stretched = [&](double to) {
        std::vector<std::pair<int, TriangleBvh::Triangle>> moved;
        for (std::size_t i = 0; i < surface.size(); ++i) {
            TriangleBvh::Triangle t = surface[i];
            bool any = false;
            for (glm::dvec3& corner : t)
                if (corner.x > 1.99) corner.x = to, any = true;
            if (any) moved.emplace_back(int(i), t);
        }
        return moved;
    };
    const PatchedTriangleBvh out = bvh.replaced(stretched(3.0));
    EXPECT_EQ(out.replacedCount(), 280u) << "the side and its neighbours' edge triangles";
    EXPECT_EQ(out.signedCrossings(beyond_the_side, d), 1) << "inside the box pushed out";
    EXPECT_EQ(out.signedCrossings({1.0, 1.0, 1.0}, d), 1);
    EXPECT_EQ(bvh.signedCrossings(beyond_the_side, d), 0) << "the hierarchy replaced from is as it was";
    // Every triangle but one side's moved: more than a quarter, built anew.
    std::vector<std::pair<int, TriangleBvh::Triangle>> all;
    for (std::size_t i = 200; i < surface.size(); ++i) {
        TriangleBvh::Triangle t = surface[i];
        for (glm::dvec3& corner : t) corner += glm::dvec3(0.0, 0.0, 10.0);
        all.emplace_back(int(i), t);
    }
    const PatchedTriangleBvh rebuilt = out.replaced(all);
    EXPECT_EQ(rebuilt.replacedCount(), 0u);
    EXPECT_EQ(rebuilt.size(), surface.size());
    // The first side's triangles as the first edit left them, the others moved up by 10.
    const TriangleBvh::Closest near_first_side = rebuilt.closest({-0.5, 1.0, 1.0});
    EXPECT_EQ(near_first_side.squared_distance, 0.25);
    EXPECT_LT(near_first_side.triangle, 200);
    EXPECT_EQ(rebuilt.closest({1.0, 1.0, 12.5}).squared_distance, 0.25) << "the top, moved up by 10";
}
