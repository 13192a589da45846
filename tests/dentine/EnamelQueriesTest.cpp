// The enamel's questions (plugins/dentine-robust/EnamelQueries.h) over an open box turned at a
// slant, its opening capped: the room along rays and the crossings of segments must be those of
// every wall and every cap triangle searched, though the caps are only asked where a ray can reach
// one.
#include "EnamelQueries.h"

#include "opal/mesh/TriangleBvh.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include <array>
#include <optional>
#include <random>
#include <vector>

using namespace opal;
using namespace opal::dentine;

namespace {
// A box 4 x 4 x 3 without its top, turned by `turn`; its top's corners (the cap's border) in
// `rim`.
ToothMesh openBox(const glm::dquat& turn, std::array<glm::dvec3, 4>& rim) {
    ToothMesh mesh;
    std::array<ToothMesh::VertexHandle, 8> v;
    for (int k = 0; k < 8; ++k) {
        const glm::dvec3 corner(k & 1 ? 2.0 : -2.0, k & 2 ? 2.0 : -2.0, k & 4 ? 1.5 : -1.5);
        const glm::dvec3 p = turn * corner;
        v[std::size_t(k)] = mesh.add_vertex(ToothMesh::Point(float(p.x), float(p.y), float(p.z)));
    }
    auto quad = [&](int a, int b, int c, int d) {
        mesh.add_face(v[std::size_t(a)], v[std::size_t(b)], v[std::size_t(c)]);
        mesh.add_face(v[std::size_t(a)], v[std::size_t(c)], v[std::size_t(d)]);
    };
    quad(0, 2, 3, 1);  // bottom, facing down
    quad(0, 1, 5, 4), quad(1, 3, 7, 5), quad(3, 2, 6, 7), quad(2, 0, 4, 6);
    const int top[4] = {4, 5, 7, 6};
    for (int k = 0; k < 4; ++k) {
        const auto& q = mesh.point(v[std::size_t(top[k])]);
        rim[std::size_t(k)] = glm::dvec3(q[0], q[1], q[2]);
    }
    return mesh;
}
}  // namespace

TEST(EnamelQueries, FindsTheRoomAndTheCapCrossingsThatSearchingEveryTriangleFinds) {
    const glm::dquat turn = glm::angleAxis(0.7, glm::normalize(glm::dvec3(1.0, 0.4, -0.3)));
    std::array<glm::dvec3, 4> rim;
    const ToothMesh box = openBox(turn, rim);
    const EnamelQueries::Caps caps = {{{rim[0], rim[1], rim[2]}, {rim[0], rim[2], rim[3]}}};
    const EnamelQueries queries(box, caps);
    // Every triangle, searched by hierarchies over the walls and over the cap of their own.
    std::vector<TriangleBvh::Triangle> walls;
    for (const auto f : box.faces()) {
        TriangleBvh::Triangle t;
        int k = 0;
        for (const auto w : box.fv_range(f)) {
            const auto& q = box.point(w);
            t[std::size_t(k++)] = glm::dvec3(q[0], q[1], q[2]);
        }
        walls.push_back(t);
    }
    const TriangleBvh all_walls(walls), all_caps(std::vector<TriangleBvh::Triangle>(caps[0].begin(), caps[0].end()));
    std::mt19937 random(5);
    std::uniform_real_distribution<double> inside(-1.9, 1.9), height(-1.4, 1.4), any(-1.0, 1.0), length(0.1, 6.0);
    int cap_hits = 0, wall_hits = 0, misses = 0;
    for (int query = 0; query < 3000; ++query) {
        const glm::dvec3 origin = turn * glm::dvec3(inside(random), inside(random), height(random));
        // Half the rays nearly along the cap's plane, where it is hardest to tell.
        glm::dvec3 local(any(random), any(random), any(random));
        if (query % 2) local.z *= 0.02;
        const glm::dvec3 direction = turn * glm::normalize(local);
        const double farthest = length(random), farthest_cap = query % 3 ? farthest : 0.5 * farthest;
        bool at_cap = false;
        const std::optional<double> room = queries.room(origin, direction, farthest, &at_cap, farthest_cap);
        const std::optional<double> wall = all_walls.firstHit(origin, direction, farthest);
        const std::optional<double> cap = all_caps.firstHit(origin, direction, wall ? *wall : std::min(farthest, farthest_cap));
        const std::optional<double> expected = cap ? cap : wall;
        ASSERT_EQ(room.has_value(), expected.has_value()) << "query " << query;
        if (!room) {
            ++misses;
            continue;
        }
        EXPECT_EQ(*room, *expected) << "query " << query;
        EXPECT_EQ(at_cap, cap.has_value()) << "query " << query;
        (at_cap ? cap_hits : wall_hits) += 1;
        // The segment to where the ray ends (or a little short of it) crosses the cap as the ray does.
        const glm::dvec3 end = origin + (query % 4 ? 1.0 : 0.9) * *room * direction;
        const std::optional<double> crossing = queries.capCrossing(origin, end);
        const double span = glm::length(end - origin);
        const std::optional<double> cap_on_segment = all_caps.firstHit(origin, (end - origin) / span, span);
        ASSERT_EQ(crossing.has_value(), cap_on_segment.has_value()) << "query " << query;
        if (crossing) {
            EXPECT_DOUBLE_EQ(*crossing, std::min(1.0, *cap_on_segment / span)) << "query " << query;
        }
    }
    // The rays met the cap, the walls, and nothing, each many times.
    EXPECT_GT(cap_hits, 100);
    EXPECT_GT(wall_hits, 200);
    EXPECT_GT(misses, 200);
}
