// The walk through a tooth's own surfaces (optics/SurfaceTransport.h), against the ball walk of
// LayeredSlab and closed forms.

#include "opal/optics/Fresnel.h"
#include "opal/optics/LayeredSlab.h"
#include "opal/optics/LayeredTransportTable.h"
#include "opal/optics/SurfaceTransport.h"

#include "Icosphere.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>

#include <unistd.h>

using namespace opal;
using namespace opal::optics;

namespace {
// The light of a uniform world of radiance 1: only band 0, int Y_00 dw = 4 pi Y_00.
std::array<glm::dvec3, kHarmonics> uniformWorld() {
    std::array<glm::dvec3, kHarmonics> light{};
    light[0] = glm::dvec3(4.0 * std::numbers::pi * 0.282094791773878);
    return light;
}

// Two nested balls' shape, smooth (the normals of a sphere).
ToothShape shapeOf(const IndexedTriangles& enamel, const IndexedTriangles& dentine) {
    ToothShape shape{enamel, dentine, {}, {}};
    for (const glm::vec3& p : enamel.positions) shape.enamel_normals.push_back(glm::normalize(p));
    for (const glm::vec3& p : dentine.positions) shape.dentine_normals.push_back(glm::normalize(p));
    return shape;
}

// The pole of the 6 mm ball with 1.3 mm of enamel, as triangles, walked with 6,000 paths.
const glm::vec3 kPole(0.f, 0.f, 6.f), kUp(0.f, 0.f, 1.f);
SurfaceTransport walkBallPole(const Material& m) {
    const IndexedTriangles enamel = test::icosphere(5, 6.f), dentine = test::icosphere(5, 4.7f);
    SurfaceTransportSettings settings;
    settings.paths = 6000;
    return walkSurfaceTransport(shapeOf(enamel, dentine), m, {kPole}, {kUp}, settings);
}

double total(const SurfaceTransport& t, std::size_t point, int channel, const std::array<glm::dvec3, kHarmonics>& light) {
    double sum = 0.0;
    for (int part = 0; part < kSurfaceTransportParts; ++part) sum += t.light(point, SurfaceTransportPart(part), light)[channel];
    return sum;
}
}  // namespace

TEST(SphericalHarmonics, AreOrthonormalOverTheSphere) {
    // A midpoint rule over the sphere in (cos theta, phi).
    constexpr int n = 200;
    double gram[kHarmonics][kHarmonics] = {};
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < 2 * n; ++j) {
            const double z = -1.0 + (i + 0.5) * 2.0 / n, phi = (j + 0.5) * std::numbers::pi / n, s = std::sqrt(1.0 - z * z);
            const std::array<double, kHarmonics> y = sphericalHarmonics({s * std::cos(phi), s * std::sin(phi), z});
            for (int a = 0; a < kHarmonics; ++a)
                for (int b = 0; b < kHarmonics; ++b) gram[a][b] += y[a] * y[b] * (2.0 / n) * (std::numbers::pi / n);
        }
    for (int a = 0; a < kHarmonics; ++a)
        for (int b = 0; b < kHarmonics; ++b) EXPECT_NEAR(gram[a][b], a == b ? 1.0 : 0.0, 2e-4) << a << " " << b;
}

TEST(SphericalHarmonics, AMapProjectsOntoItsOwnBandsAndTurnsWithTheRotation) {
    // A map of radiance 1 + y + x (in the map's frame): bands 0 and 1 only.
    EnvironmentImage image;
    image.width = 256, image.height = 128;
    image.rgb.resize(std::size_t(image.width * image.height * 3));
    for (int row = 0; row < image.height; ++row)
        for (int column = 0; column < image.width; ++column) {
            const glm::vec3 d = equirectToDirection(glm::vec2((column + 0.5f) / image.width, (row + 0.5f) / image.height));
            for (int c = 0; c < 3; ++c) image.rgb[3 * std::size_t(row * image.width + column) + std::size_t(c)] = 1.f + d.y + d.x;
        }
    const double y00 = 0.282094791773878, y1 = 0.488602511902920;
    const std::array<glm::dvec3, kHarmonics> straight = projectEnvironment(image, 0.0);
    EXPECT_NEAR(straight[0].r, 4.0 * std::numbers::pi * y00, 1e-3);
    EXPECT_NEAR(straight[1].r, 4.0 * std::numbers::pi / 3.0 / y1 * y1 * y1, 2e-3);  // int y Y_1-1 = (4 pi / 3) * 0.4886
    EXPECT_NEAR(straight[3].r, straight[1].r, 2e-3);                                // the x part, as large
    EXPECT_NEAR(straight[2].r, 0.0, 2e-3);
    for (int k = 4; k < kHarmonics; ++k) EXPECT_NEAR(straight[k].r, 0.0, 2e-3) << k;
    // Turned a quarter about +Y, the map's +X looks along the scene's -Z or +Z; the x part moves to z.
    const std::array<glm::dvec3, kHarmonics> turned = projectEnvironment(image, 90.0);
    EXPECT_NEAR(std::abs(turned[2].r), straight[3].r, 2e-3);
    EXPECT_NEAR(turned[3].r, 0.0, 2e-3);
    EXPECT_NEAR(turned[1].r, straight[1].r, 2e-3);
}

TEST(SurfaceTransport, ABallOfTheToothsSurfacesSendsOutWhatTheBallWalkDoes) {
    // The 6 mm ball with 1.3 mm of enamel, as triangles: the same physics as simulateBall, through
    // another geometry (a hierarchy of triangles rather than spheres) and walked the other way
    // (from the point out, rather than from the light in). Green, Table 1.
    const Material m = Material::paperDefaults();
    const SurfaceTransport t = walkBallPole(m);
    const BallResponse ball = simulateBall(slabChannel(m, 1), 1.3, 6.0, tableWalkSettings(6000, 1.3));
    const auto light = uniformWorld();
    const double ball_total = ball.near_enamel.share + ball.near_dentine.share + ball.far.share;
    EXPECT_NEAR(total(t, 0, 1, light), ball_total, 0.05 * ball_total);
    EXPECT_NEAR(t.light(0, SurfaceTransportPart::Dentine, light).g, ball.near_dentine.share, 0.08 * ball.near_dentine.share);
    EXPECT_NEAR(t.light(0, SurfaceTransportPart::FarSide, light).g, ball.far.share, 0.25 * ball.far.share + 0.003);
    // Blue scatters most in the enamel: more of it comes back from the enamel alone.
    EXPECT_GT(t.light(0, SurfaceTransportPart::Enamel, light).b, 1.2 * t.light(0, SurfaceTransportPart::Enamel, light).r);
    // Lit from above only (radiance 1 + z), the pole sees more than it would from below: band 1
    // carries the light's direction, and <P1> of the ball's near light is positive.
    std::array<glm::dvec3, kHarmonics> from_above = light;
    from_above[2] = glm::dvec3(4.0 * std::numbers::pi / 3.0 * 0.488602511902920);
    EXPECT_GT(total(t, 0, 1, from_above), 1.3 * total(t, 0, 1, light));
}

TEST(SurfaceTransport, WithoutAbsorptionEveryPathLeaves) {
    // The white furnace on a shape that meets its own light again (a dumbbell of two balls, the
    // second seen by the first): every path that crosses the surface leaves into the open.
    Material m = Material::paperDefaults();
    m.enamel.sigma_a = m.dentine.sigma_a = glm::dvec3(0.0);
    m.saliva = false;
    IndexedTriangles enamel = test::icosphere(4, 3.f), dentine = test::icosphere(4, 2.f);
    // A second enamel ball beside the first, 1 mm away.
    const IndexedTriangles second = test::icosphere(4, 3.f);
    const std::uint32_t base = std::uint32_t(enamel.positions.size());
    for (const glm::vec3& p : second.positions) enamel.positions.push_back(p + glm::vec3(7.f, 0.f, 0.f));
    for (std::uint32_t i : second.indices) enamel.indices.push_back(base + i);
    SurfaceTransportSettings settings;
    settings.paths = 1500;
    settings.outside_bounces = 50;
    const SurfaceTransport t =
        walkSurfaceTransport(ToothShape{enamel, dentine, {}, {}}, m, {glm::vec3(3.f, 0.f, 0.f), glm::vec3(0.f, 0.f, 3.f)}, {glm::vec3(1.f, 0.f, 0.f), glm::vec3(0.f, 0.f, 1.f)}, settings);
    const double entering = frontFaceDiffuseTransmittance(slabChannel(m, 1));
    for (std::size_t point : {0u, 1u}) EXPECT_NEAR(total(t, point, 1, uniformWorld()), entering, 0.01 * entering) << point;
}

TEST(SurfaceTransport, AHollowSeesItselfWhereTheSkyWouldLightIt) {
    // The point between two balls facing the second sees less of a sky from that side than a
    // ball alone: the second ball hides it, and sends back only what it scatters.
    const Material m = Material::paperDefaults();
    IndexedTriangles enamel = test::icosphere(4, 3.f);
    const IndexedTriangles dentine = test::icosphere(4, 2.f);
    SurfaceTransportSettings settings;
    settings.paths = 1500;
    const std::vector<glm::vec3> point = {glm::vec3(3.f, 0.f, 0.f)}, normal = {glm::vec3(1.f, 0.f, 0.f)};
    const SurfaceTransport alone = walkSurfaceTransport(ToothShape{enamel, dentine, {}, {}}, m, point, normal, settings);
    const IndexedTriangles second = test::icosphere(4, 3.f);
    const std::uint32_t base = std::uint32_t(enamel.positions.size());
    for (const glm::vec3& p : second.positions) enamel.positions.push_back(p + glm::vec3(6.5f, 0.f, 0.f));
    for (std::uint32_t i : second.indices) enamel.indices.push_back(base + i);
    const SurfaceTransport hidden = walkSurfaceTransport(ToothShape{enamel, dentine, {}, {}}, m, point, normal, settings);
    // A world lit from +X only (radiance max(0, x), bands 0-2 of it).
    std::array<glm::dvec3, kHarmonics> from_x{};
    from_x[0] = glm::dvec3(std::numbers::pi * 0.282094791773878);
    from_x[3] = glm::dvec3(4.0 * std::numbers::pi / 3.0 * 0.488602511902920 * 0.5);
    EXPECT_LT(total(hidden, 0, 1, from_x), 0.8 * total(alone, 0, 1, from_x));
}

TEST(SurfaceTransport, AWalkIsReadBackFromTheCacheAsItWasWritten) {
    const std::filesystem::path cache = std::filesystem::temp_directory_path() / ("opal-surface-transport-" + std::to_string(::getpid()));
    std::filesystem::remove_all(cache);
    ::setenv("OPAL_CACHE_DIR", cache.c_str(), 1);
    const Material m = Material::paperDefaults();
    const ToothShape shape{test::icosphere(3, 4.f), test::icosphere(3, 3.f), {}, {}};
    SurfaceTransportSettings settings;
    settings.paths = 64;
    const std::vector<glm::vec3> at = {glm::vec3(0.f, 0.f, 4.f)}, up = {glm::vec3(0.f, 0.f, 1.f)};
    const SurfaceTransport walked = cachedSurfaceTransport(shape, m, at, up, settings);
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(cache / "surface-transport"), std::filesystem::directory_iterator()), 1);
    const SurfaceTransport read = cachedSurfaceTransport(shape, m, at, up, settings);
    EXPECT_EQ(read.coefficientData(), walked.coefficientData());
    // Another material is another walk.
    Material other = m;
    other.dentine.sigma_a *= 2.0;
    const SurfaceTransport darker = cachedSurfaceTransport(shape, other, at, up, settings);
    EXPECT_LT(darker.light(0, SurfaceTransportPart::Dentine, uniformWorld()).g, walked.light(0, SurfaceTransportPart::Dentine, uniformWorld()).g);
    ::unsetenv("OPAL_CACHE_DIR");
    std::filesystem::remove_all(cache);
}

TEST(SurfaceTransport, LightFromOneSideLeavesTowardsTheOtherThroughForwardScatteringEnamel) {
    // The pole of the 6 mm ball, lit from +x (radiance 1 + x): the light it sends out came in,
    // through enamel of g 0.96, mostly heading to -x, so it leaves more towards -x than +x; the
    // slope s = 4 E[G x] / E[G] (SurfaceTransport.h) says so in the scene's frame. Under uniform
    // light there is no side to favour.
    const Material m = Material::paperDefaults();
    const SurfaceTransport t = walkBallPole(m);
    const PointFrame frame = pointFrame(glm::dvec3(kUp));
    // The slope of one part's light, or (no part) of the three together.
    auto slope = [&](const std::array<glm::dvec3, kHarmonics>& light, std::optional<SurfaceTransportPart> part, int channel) {
        glm::dvec3 moments(0.0);
        for (int p = 0; p < kSurfaceTransportParts; ++p) {
            if (part && SurfaceTransportPart(p) != *part) continue;
            const std::array<glm::vec3, 3> part_moments = t.exitMoments(0, SurfaceTransportPart(p), light);
            moments += glm::dvec3(part_moments[0][channel], part_moments[1][channel], part_moments[2][channel]);
        }
        return 4.0 * (moments.y * frame.tangent + moments.z * frame.bitangent) / moments.x;
    };
    const auto uniform = uniformWorld();
    std::array<glm::dvec3, kHarmonics> from_plus_x = uniform;
    from_plus_x[3] = glm::dvec3(4.0 * std::numbers::pi / 3.0 * 0.488602511902920);
    double sideways[3] = {};
    for (int channel = 0; channel < 3; ++channel) {
        // Both from the same paths, whose own noise (several hundredths in one part's s at these
        // paths) is in both alike.
        const glm::dvec3 even = slope(uniform, SurfaceTransportPart::Enamel, channel);
        const glm::dvec3 lit = slope(from_plus_x, SurfaceTransportPart::Enamel, channel) - even;
        EXPECT_LT(lit.x, -0.08) << "channel " << channel;  // measured -0.29, -0.21, -0.14
        EXPECT_LT(std::abs(lit.y), 0.3 * std::abs(lit.x)) << "channel " << channel;
        EXPECT_NEAR(lit.z, 0.0, 1e-9);  // across the surface only
        EXPECT_LT(glm::length(even), 0.2) << "channel " << channel;
        // The light of all three parts, from every path: the spread of each path's light round
        // its mean is all that is left of the noise of the starts (measured 0.022-0.027).
        EXPECT_LT(glm::length(slope(uniform, std::nullopt, channel)), 0.05) << "channel " << channel;
        sideways[channel] = lit.x;
    }
    // Red scatters least (sigma_s 6 against 18.6 for blue): it keeps the direction it came in
    // best.
    EXPECT_LT(sideways[0], sideways[2] - 0.05);
    // Nothing absorbed, every path's light is the world's, whichever way it started: the light of
    // the three parts has no slope, rather than the noise of where the paths started (which the
    // walk takes off with the paths' own mean of x, SurfaceTransport.cpp).
    Material white = m;
    white.enamel.sigma_a = glm::dvec3(0.0);
    white.dentine.sigma_a = glm::dvec3(0.0);
    const SurfaceTransport furnace = walkBallPole(white);
    for (int channel = 0; channel < 3; ++channel) {
        glm::dvec3 moments(0.0);
        for (int p = 0; p < kSurfaceTransportParts; ++p) {
            const std::array<glm::vec3, 3> part = furnace.exitMoments(0, SurfaceTransportPart(p), uniform);
            moments += glm::dvec3(part[0][channel], part[1][channel], part[2][channel]);
        }
        EXPECT_LT(4.0 * std::hypot(moments.y, moments.z) / moments.x, 0.01) << "channel " << channel;  // measured 0.001-0.004
    }
    // E[G] over the cosine-weighted exit directions is the light before the front face's
    // transmittance: at least the transmitted row, which takes T <= 1 of it.
    const std::array<glm::vec3, 3> moments = t.exitMoments(0, SurfaceTransportPart::Enamel, uniform);
    EXPECT_GT(moments[0].g, t.light(0, SurfaceTransportPart::Enamel, uniform).g);
}
