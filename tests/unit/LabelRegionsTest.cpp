#include "GridMeshes.h"

#include "opal/app/SceneLoading.h"
#include "opal/layers/EnamelThickness.h"
#include "opal/mesh/BoundaryLoops.h"
#include "opal/mesh/LabelRegions.h"
#include "opal/mesh/MeshGeometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <utility>

using namespace opal;

namespace {
const OpenMesh::Vec4uc pink(200, 90, 90, 255), tooth_a(230, 230, 200, 255), tooth_b(100, 150, 250, 255);

// A width x height grid of unit squares (GridMeshes.h), square (x, y)'s lower triangle (0) and
// upper one (1) coloured by colourOf(x, y, triangle).
template <class ColourOf>
ToothMesh labelledGrid(int width, int height, ColourOf colourOf) {
    ToothMesh mesh;
    const std::vector<ToothMesh::FaceHandle> faces = test::addSquareGrid(mesh, width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int triangle = 0; triangle < 2; ++triangle)
                mesh.set_color(faces[std::size_t(2 * (y * width + x) + triangle)], colourOf(x, y, triangle));
    recomputeNormals(mesh);
    return mesh;
}

// A 12 x 4 strip of unit squares: columns 0-3 "tooth a", 4-7 gingiva, 8-11 "tooth b", and a
// one-square island of "tooth a" colour inside the gingiva's row 3.
ToothMesh labelledStrip() {
    return labelledGrid(12, 4, [](int x, int y, int) {
        return (x == 5 && y == 3) ? tooth_a : x < 4 ? tooth_a : x < 8 ? pink : tooth_b;
    });
}
}  // namespace

TEST(LabelRegions, EachConnectedLabelIsARegionOfItsOwnLargestFirst) {
    const ToothMesh strip = labelledStrip();
    EXPECT_EQ(distinctFaceColours(strip, 64), 3u);
    const std::vector<LabelRegion> regions = splitByFaceColour(strip);
    ASSERT_EQ(regions.size(), 4u);  // tooth a, gingiva, tooth b, and the island of tooth a's colour
    std::size_t faces = 0;
    for (const LabelRegion& region : regions) {
        faces += region.mesh.n_faces();
        for (const auto f : region.mesh.faces()) EXPECT_EQ(region.mesh.color(f), region.colour);
    }
    EXPECT_EQ(faces, strip.n_faces()) << "every face lands in exactly one region";
    EXPECT_NEAR(regions[0].area_mm2, 16.0, 1e-9);  // a tooth: 4 x 4
    EXPECT_NEAR(regions[2].area_mm2, 15.0, 1e-9);  // the gingiva less the island
    EXPECT_EQ(regions[2].colour, pink);
    EXPECT_NEAR(regions[3].area_mm2, 1.0, 1e-9);
    EXPECT_EQ(regions[3].colour, tooth_a);
    // The border column x = 4 belongs to both sides: its five vertices are in each.
    EXPECT_EQ(regions[0].mesh.n_vertices(), 25u);
    EXPECT_EQ(regions[2].mesh.n_vertices(), 25u);
}

TEST(LabelRegions, ASegmentedScanBecomesItsGingivaAndItsTeeth) {
    // 16 columns: tooth a (0-3), gingiva (4-11), tooth b (12-15), and in the gingiva one
    // triangle of tooth a's colour, alone: it joins the gingiva around it; and two of it side by
    // side, a sliver under a twentieth of a tooth's 32 faces, which becomes gingiva of its own.
    const ToothMesh mesh = labelledGrid(16, 8, [](int x, int y, int triangle) {
        if ((x == 9 && y == 1) || (x == 7 && y == 2 && triangle == 0)) return tooth_a;
        return x < 4 ? tooth_a : x < 12 ? pink : tooth_b;
    });
    const Tooth scan("arch", std::make_shared<const ToothMesh>(mesh), ToothType::Molar, Jaw::Lower);
    auto parts = splitByLabels(scan);
    ASSERT_TRUE(parts) << parts.error();
    ASSERT_EQ(parts->size(), 4u);
    EXPECT_EQ(parts->front().role(), SurfaceRole::Gingiva);
    EXPECT_EQ(parts->front().name(), "arch gingiva");
    EXPECT_EQ(parts->front().triangleCount(), 126u);  // 128, less the sliver's 2; the lone triangle is back
    EXPECT_EQ((*parts)[1].name(), "arch tooth 1");
    EXPECT_TRUE((*parts)[1].isTooth());
    EXPECT_TRUE((*parts)[2].isTooth());
    EXPECT_EQ((*parts)[3].name(), "arch gingiva #1");
    EXPECT_EQ((*parts)[3].role(), SurfaceRole::Gingiva) << "a sliver gets no dentine";
    EXPECT_EQ((*parts)[3].triangleCount(), 2u);

    ToothMesh one_colour = labelledStrip();
    for (const auto f : one_colour.faces()) one_colour.set_color(f, pink);
    const Tooth uniform("crown", std::make_shared<const ToothMesh>(one_colour), ToothType::Molar, Jaw::Lower);
    const auto refused = splitByLabels(uniform);
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error(), "crown: its faces and vertices carry no labels (one colour)");

    // Labels on the vertices: each face takes its corners' majority.
    ToothMesh by_vertex = mesh;
    for (const auto v : by_vertex.vertices()) by_vertex.set_color(v, by_vertex.point(v)[0] < 4.5f ? tooth_a : pink);
    for (const auto f : by_vertex.faces()) by_vertex.set_color(f, OpenMesh::Vec4uc(255, 255, 255, 255));
    Tooth vertex_labelled("arch", std::make_shared<const ToothMesh>(by_vertex), ToothType::Molar, Jaw::Lower);
    vertex_labelled.setColourFlags(true, false);
    auto halves = splitByLabels(vertex_labelled);
    ASSERT_TRUE(halves) << halves.error();
    ASSERT_EQ(halves->size(), 2u);
    EXPECT_EQ(halves->front().triangleCount() + halves->back().triangleCount(), mesh.n_faces());
    // Column 4 (x 4..5) has two corners at x = 5 (pink) in one triangle and one in the other.
    EXPECT_EQ((*halves)[1].triangleCount(), 4u * 8u * 2u + 8u);
}

// A label painted face by face can meet itself at a single vertex: two fans of one region
// around it. Such a region's border passes the vertex twice, so it has no simple loop to cap
// and no inside for a dentine; the smaller fan goes to the region beside it.
TEST(LabelRegions, ARegionThatMeetsItselfAtAVertexIsUnpinched) {
    // 5 x 5 unit squares of gingiva; tooth a on squares (1,1) and (2,2), which meet only at the
    // vertex (2,2), and joined the long way round through (1,0), (2,0), (3,0), (3,1), (3,2),
    // which encloses the gingiva's square (2,1): a region of its own, pinched at (2,2) too.
    const std::set<std::pair<int, int>> tooth_squares = {{1, 1}, {2, 2}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}};
    const ToothMesh mesh =
        labelledGrid(5, 5, [&](int x, int y, int) { return tooth_squares.count({x, y}) ? tooth_a : pink; });
    const std::vector<LabelRegion> regions = splitByFaceColour(mesh);
    // One of the two squares at the pinch went over to the enclosed gingiva, which opened the
    // tooth's ring: the outer gingiva (17 squares), the tooth (7 squares less one) and the
    // enclosed square with the one it got.
    ASSERT_EQ(regions.size(), 3u);
    EXPECT_EQ(regions[0].colour, pink);
    EXPECT_EQ(regions[0].mesh.n_faces(), 34u);
    EXPECT_EQ(regions[1].colour, tooth_a);
    EXPECT_EQ(regions[1].mesh.n_faces(), 12u);
    EXPECT_EQ(regions[2].mesh.n_faces(), 4u);
    for (const LabelRegion* region : {&regions[0], &regions[1], &regions[2]}) {
        std::map<int, int> on_loops;
        for (const BoundaryLoop& loop : boundaryLoops(region->mesh))
            for (const auto v : loop.vertices) EXPECT_EQ(++on_loops[v.idx()], 1) << "a border vertex met twice";
        for (const auto v : region->mesh.vertices()) EXPECT_TRUE(region->mesh.is_manifold(v));
    }
}

TEST(LabelRegions, TheTeethOfASplitArchAreTypedByTheirPlaceAlongIt) {
    // Fourteen small labelled squares on a U in the z = 0 plane (the arch's opening towards +y),
    // and a large gingiva square apart from them.
    ToothMesh mesh;
    const auto square = [&mesh](double x, double y, double half, OpenMesh::Vec4uc colour) {
        const auto a = mesh.add_vertex({float(x - half), float(y - half), 0.f}), b = mesh.add_vertex({float(x + half), float(y - half), 0.f}),
                   c = mesh.add_vertex({float(x + half), float(y + half), 0.f}), d = mesh.add_vertex({float(x - half), float(y + half), 0.f});
        mesh.set_color(mesh.add_face(a, b, c), colour);
        mesh.set_color(mesh.add_face(a, c, d), colour);
    };
    std::vector<double> xs;
    for (int i = 0; i < 14; ++i) {
        const double angle = M_PI * (0.05 + 0.9 * i / 13.0);  // from the right end round to the left
        const double x = 25.0 * std::cos(angle), y = 20.0 - 30.0 * std::sin(angle);
        square(x, y, 1.0, OpenMesh::Vec4uc(std::uint8_t(10 + 10 * i), 200, 100, 255));
        xs.push_back(x);
    }
    square(0.0, 60.0, 20.0, pink);
    recomputeNormals(mesh);
    auto parts = splitByLabels(Tooth("arch", std::make_shared<const ToothMesh>(mesh), ToothType::Molar, Jaw::Lower));
    ASSERT_TRUE(parts) << parts.error();
    ASSERT_EQ(parts->size(), 15u);
    std::map<ToothType, int> count;
    for (const Tooth& part : *parts) {
        if (!part.isTooth()) continue;
        ++count[part.type()];
        const double x = part.bounds().centre().x;
        const ToothType expected = std::abs(x) < 6.0 ? ToothType::Incisor : std::abs(x) > 22.0 ? ToothType::Molar : part.type();
        EXPECT_EQ(part.type(), expected) << part.name() << " at x = " << x;
        EXPECT_EQ(part.enamelThickness().t_max_mm, layers::defaultEnamelThickness(part.type()).t_max_mm);
    }
    EXPECT_EQ(count[ToothType::Incisor], 4);
    EXPECT_EQ(count[ToothType::Canine], 2);
    EXPECT_EQ(count[ToothType::Premolar], 4);
    EXPECT_EQ(count[ToothType::Molar], 4);
}
