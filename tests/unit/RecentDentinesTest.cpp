// The robust builder's memory of the teeth it built lately (plugins/dentine-robust): which
// versions of a tooth it keeps, and what it finds of them.
#include "RecentDentines.h"

#include <gtest/gtest.h>

#include <memory>

using namespace opal;
using namespace opal::dentine;

namespace {
// A strip of `n` squares, two triangles each, its bottom row of vertices lifted by `bottom_lift`
// and its top row by `top_lift` (an edit that moves half of the vertices).
ToothMesh strip(int n, float bottom_lift = 0.0f, float top_lift = 0.0f) {
    ToothMesh mesh;
    std::vector<ToothMesh::VertexHandle> bottom, top;
    for (int i = 0; i <= n; ++i) {
        bottom.push_back(mesh.add_vertex({float(i), 0.0f, bottom_lift}));
        top.push_back(mesh.add_vertex({float(i), 1.0f, top_lift}));
    }
    for (int i = 0; i < n; ++i) {
        mesh.add_face(bottom[i], bottom[i + 1], top[i + 1]);
        mesh.add_face(bottom[i], top[i + 1], top[i]);
    }
    return mesh;
}

Tooth toothOf(ToothMesh mesh) {
    Tooth tooth("strip", std::make_shared<const ToothMesh>(std::move(mesh)), ToothType::Molar, Jaw::Lower);
    tooth.overrideHeightAxis({0.0, 1.0, 0.0});
    return tooth;
}
}  // namespace

// Three versions of one tooth, each with half of its vertices moved from the others (too many for
// an edit of one another), and another tooth between them: of the first tooth only the two newest
// versions are kept, and the oldest is not found; the other tooth is; a version that a newer one
// differs from by little is found as an edit of the newer.
TEST(RecentDentines, KeepsTheTwoNewestVersionsOfOneMesh) {
    RecentDentines recent;
    const EnamelThickness thickness{0.5, 2.0};
    const Tooth first = toothOf(strip(8)), second = toothOf(strip(8, 0.5f)), third = toothOf(strip(8, 0.0f, 0.5f));
    const Tooth other = toothOf(strip(5));
    const std::uint64_t connectivity = RecentDentines::connectivityOf(first.enamel());
    ASSERT_EQ(RecentDentines::connectivityOf(third.enamel()), connectivity) << "the same mesh, moved";
    ASSERT_NE(RecentDentines::connectivityOf(other.enamel()), connectivity);
    for (const Tooth* tooth : {&first, &other, &second, &third})
        recent.remember(*tooth, RecentDentines::connectivityOf(tooth->enamel()), thickness, tooth->enamelShared(), nullptr);

    for (const Tooth* kept : {&second, &third}) {
        const auto found = recent.find(*kept, connectivity, thickness, 0.25);
        ASSERT_TRUE(found.has_value());
        EXPECT_TRUE(found->moved.empty()) << "a version kept is found as it was";
        EXPECT_EQ(found->enamel, kept->enamelShared());
    }
    EXPECT_FALSE(recent.find(first, connectivity, thickness, 0.25).has_value()) << "the oldest version is no longer kept";
    const auto found_other = recent.find(other, RecentDentines::connectivityOf(other.enamel()), thickness, 0.25);
    ASSERT_TRUE(found_other.has_value());
    EXPECT_TRUE(found_other->moved.empty()) << "another mesh's entry is kept";
    // A fourth version one vertex away from the third: an edit of it.
    ToothMesh near_third = strip(8, 0.0f, 0.5f);
    near_third.set_point(ToothMesh::VertexHandle(0), {0.0f, 0.0f, 0.1f});
    const auto edit = recent.find(toothOf(near_third), connectivity, thickness, 0.25);
    ASSERT_TRUE(edit.has_value());
    EXPECT_EQ(edit->enamel, third.enamelShared());
    EXPECT_EQ(edit->moved, std::vector<int>{0});
    // At another thickness, none.
    EXPECT_FALSE(recent.find(third, connectivity, {0.5, 2.5}, 0.25).has_value());
}
