#include "opal/mesh/MeshGeometry.h"
#include "opal/scene/Environment.h"
#include "opal/scene/Material.h"
#include "opal/scene/Scene.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace opal;

namespace {
// A surface of revolution about +Y: wide at the top (the crown), narrow at the bottom (the
// neck or a root); optionally open at the narrow end, as crown shells are at the cervical margin.
ToothMesh taperedTooth(bool open_at_narrow_end) {
    ToothMesh mesh;
    const int rings = 12, segments = 24;
    std::vector<std::vector<ToothMesh::VertexHandle>> grid(rings + 1);
    for (int r = 0; r <= rings; ++r) {
        const double h = static_cast<double>(r) / rings;  // 0 bottom .. 1 top
        const double radius = 1.0 + 4.0 * h;              // narrow bottom, wide top
        for (int s = 0; s < segments; ++s) {
            const double a = glm::two_pi<double>() * s / segments;
            grid[r].push_back(mesh.add_vertex({static_cast<float>(radius * std::cos(a)), static_cast<float>(10.0 * h),
                                               static_cast<float>(radius * std::sin(a))}));
        }
    }
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const int t = (s + 1) % segments;
            mesh.add_face(grid[r][s], grid[r + 1][s], grid[r + 1][t]);
            mesh.add_face(grid[r][s], grid[r + 1][t], grid[r][t]);
        }
    auto cap = [&](int ring, glm::dvec3 centre, bool flip) {
        const auto c = mesh.add_vertex({static_cast<float>(centre.x), static_cast<float>(centre.y), static_cast<float>(centre.z)});
        for (int s = 0; s < segments; ++s) {
            const int t = (s + 1) % segments;
            if (flip) mesh.add_face(c, grid[ring][t], grid[ring][s]);
            else mesh.add_face(c, grid[ring][s], grid[ring][t]);
        }
    };
    cap(rings, {0, 10, 0}, true);
    if (!open_at_narrow_end) cap(0, {0, 0, 0}, false);
    recomputeNormals(mesh);
    return mesh;
}
}  // namespace

TEST(HeightAxis, ClosedToothPointsToItsWideCrownEnd) {
    const glm::dvec3 axis = estimateHeightAxis(taperedTooth(false));
    EXPECT_GT(axis.y, 0.99) << axis.x << " " << axis.y << " " << axis.z;
}

TEST(HeightAxis, OpenShellPointsFromItsMarginToTheCrown) {
    const glm::dvec3 axis = estimateHeightAxis(taperedTooth(true));
    EXPECT_GT(axis.y, 0.99) << axis.x << " " << axis.y << " " << axis.z;
}

TEST(Tooth, HasBoundsBarycentreAndAnOverridableAxis) {
    auto mesh = std::make_shared<const ToothMesh>(taperedTooth(false));
    Tooth tooth("test", mesh, ToothType::Molar, Jaw::Lower);
    EXPECT_NEAR(tooth.bounds().min.y, 0.0, 1e-6);
    EXPECT_NEAR(tooth.bounds().max.y, 10.0, 1e-6);
    EXPECT_NEAR(tooth.bounds().max.x, 5.0, 1e-6);
    // Rotational symmetry puts the barycentre on the axis; the wide top pulls it upward.
    EXPECT_NEAR(tooth.barycentre().x, 0.0, 1e-6);
    EXPECT_NEAR(tooth.barycentre().z, 0.0, 1e-6);
    EXPECT_GT(tooth.barycentre().y, 5.0);
    tooth.overrideHeightAxis({0, 0, -2});
    EXPECT_TRUE(tooth.heightAxisOverridden());
    EXPECT_NEAR(tooth.heightAxis().z, -1.0, 1e-12);
    tooth.resetHeightAxis();
    EXPECT_GT(tooth.heightAxis().y, 0.99);
}

TEST(ToothKind, GuessesFromLabFileNames) {
    EXPECT_EQ(guessToothType("molar_upper_first_crown_U3.stl"), ToothType::Molar);
    EXPECT_EQ(guessToothType("Premolar_14.ply"), ToothType::Premolar);
    EXPECT_EQ(guessToothType("incisor_upper_central.obj"), ToothType::Incisor);
    EXPECT_EQ(guessToothType("canine.stl"), ToothType::Canine);
    EXPECT_EQ(guessJaw("arch_upper.obj"), Jaw::Upper);
    EXPECT_EQ(guessJaw("molar_mandibular.ply"), Jaw::Lower);
    EXPECT_EQ(toothTypeFromString("premolar"), ToothType::Premolar);
    EXPECT_FALSE(toothTypeFromString("wisdom"));
}

TEST(StandardView, OcclusalLooksDownTheCrownAxisAndFrontLooksAcrossIt) {
    Scene scene;
    scene.teeth.emplace_back("t", std::make_shared<const ToothMesh>(taperedTooth(false)), ToothType::Molar, Jaw::Lower);
    Camera camera;
    applyStandardView(scene, StandardView::Occlusal, 1.0, camera);
    const glm::dvec3 occlusal = glm::normalize(camera.eye() - camera.target());
    EXPECT_GT(occlusal.y, 0.999);
    applyStandardView(scene, StandardView::Front, 1.0, camera);
    const glm::dvec3 front = glm::normalize(camera.eye() - camera.target());
    EXPECT_NEAR(front.y, 0.0, 1e-9);
    EXPECT_GT(camera.up().y, 0.999) << "a lower tooth stands crown up";
    applyStandardView(scene, StandardView::Lingual, 1.0, camera);
    EXPECT_NEAR(glm::dot(glm::normalize(camera.eye() - camera.target()), front), -1.0, 1e-9);
    scene.teeth.front().setJaw(Jaw::Upper);
    applyStandardView(scene, StandardView::Front, 1.0, camera);
    EXPECT_LT(camera.up().y, -0.999) << "an upper tooth hangs crown down";
}

TEST(Environment, MappingFollowsThePathTracersConvention) {
    const glm::vec2 centre = directionToEquirect({0, 0, 1});
    EXPECT_NEAR(centre.x, 0.5f, 1e-6f);
    EXPECT_NEAR(centre.y, 0.5f, 1e-6f);
    EXPECT_NEAR(directionToEquirect({1, 0, 0}).x, 0.25f, 1e-6f);
    EXPECT_NEAR(directionToEquirect({0, 1, 0}).y, 0.0f, 1e-6f);
    for (const glm::vec3& d : {glm::vec3(0.3f, 0.5f, -0.8f), glm::vec3(-0.9f, -0.1f, 0.2f), glm::vec3(0.1f, -0.95f, 0.3f)}) {
        const glm::vec3 back = equirectToDirection(directionToEquirect(d));
        EXPECT_NEAR(glm::dot(back, glm::normalize(d)), 1.0f, 1e-5f);
    }
}

TEST(Environment, IrradianceOfAUniformSkyIsItsRadianceAndOfAHalfSkyFollowsTheCosine) {
    EnvironmentImage image{128, 64, std::vector<float>(128 * 64 * 3, 0.5f)};
    for (const glm::vec3& n : {glm::vec3(0, 1, 0), glm::vec3(1, 0, 0), glm::vec3(0, -0.6f, 0.8f)})
        EXPECT_NEAR(irradianceAt(image, n).g, 0.5f, 2e-3f);
    // Light only from the upper hemisphere: E(n)/pi = L (1 + cos theta) / 2 for the angle theta
    // between n and +Y.
    for (int y = 32; y < 64; ++y)
        for (int x = 0; x < 128; ++x)
            for (int c = 0; c < 3; ++c) image.rgb[(y * 128 + x) * 3 + c] = 0.f;
    EXPECT_NEAR(irradianceAt(image, {0, 1, 0}).r, 0.5f, 3e-3f);
    EXPECT_NEAR(irradianceAt(image, {1, 0, 0}).r, 0.25f, 3e-3f);
    EXPECT_NEAR(irradianceAt(image, {0, -1, 0}).r, 0.0f, 3e-3f);
    EXPECT_NEAR(irradianceAt(image, glm::normalize(glm::vec3(0, 1, 1))).r, 0.25f * (1.f + std::sqrt(0.5f)), 3e-3f);
}

TEST(Material, PaperDefaultsAreTableOneInPerMillimetre) {
    const Material m = Material::paperDefaults();
    EXPECT_DOUBLE_EQ(m.enamel.eta, 1.63);
    EXPECT_DOUBLE_EQ(m.dentine.eta, 1.49);
    EXPECT_DOUBLE_EQ(m.saliva_eta, 1.33);
    EXPECT_NEAR(m.enamel.sigma_s.r, 6.0, 1e-12);   // 60 cm^-1 at 632 nm
    EXPECT_NEAR(m.enamel.sigma_s.g, 10.5, 1e-12);  // 105 cm^-1 at 543 nm
    // 105 (543/460)^b with b = ln(105/60)/ln(632/543)
    EXPECT_NEAR(m.enamel.sigma_s.b, 10.5 * std::pow(543.0 / 460.0, std::log(1.75) / std::log(632.0 / 543.0)), 1e-9);
    EXPECT_NEAR(m.dentine.sigma_s.b, 28.0, 1e-12);
    EXPECT_NEAR(m.dentine.sigma_a.g, 0.35, 1e-12);
    EXPECT_DOUBLE_EQ(m.enamel.g, 0.96);
    EXPECT_DOUBLE_EQ(m.dentine.g, 0.93);
    // Section 2.5's exponent is a preference of the paper's renderings (1.3), not a measurement:
    // with every order of scattering in the model the smooth surface is the physical one.
    EXPECT_DOUBLE_EQ(m.fresnel_roughness_exponent, 1.0);
}
