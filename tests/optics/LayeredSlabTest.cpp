// The layered slab's walk (optics/LayeredSlab.h) and its table, against closed forms.

#include "opal/optics/Fresnel.h"
#include "opal/optics/LayeredSlab.h"
#include "opal/optics/LayeredTransportTable.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <unistd.h>

using namespace opal;
using namespace opal::optics;

namespace {
SlabChannel tableOneGreen() {
    SlabChannel o;
    o.enamel_sigma_a = 0.03;
    o.enamel_sigma_s = 10.5;
    o.enamel_g = 0.96;
    o.dentine_sigma_a = 0.35;
    o.dentine_sigma_s = 28.0;
    o.dentine_g = 0.93;
    return o;
}

// A clear slab between two smooth faces: light entering at cosine mu outside meets the far face
// at the same angle, so with r = F(mu) and t = 1 - r it leaves the back with t^2 (1 + r^2 + ...)
// = t / (1 + r), and the front (after its first reflection inside) with t^2 r / (1 - r^2).
// Over diffuse light: 2 int ... mu dmu.
struct ClearSlab {
    double reflected = 0.0, transmitted = 0.0;
};
ClearSlab clearSlab(double eta) {
    ClearSlab s;
    constexpr int steps = 4000;
    for (int i = 0; i < steps; ++i) {
        const double mu = (i + 0.5) / steps;
        const double r = fresnelReflectance(mu, 1.0, eta), t = 1.0 - r;
        s.transmitted += 2.0 * t / (1.0 + r) * mu / steps;
        s.reflected += 2.0 * t * t * r / (1.0 - r * r) * mu / steps;
    }
    return s;
}
}  // namespace

TEST(LayeredSlab, AClearSlabTransmitsAndReflectsAsItsFacesSay) {
    SlabChannel clear;
    clear.enamel_eta = 1.63;
    clear.dentine_eta = 1.63;  // index-matched and clear: the three layers are one pane of glass
    const ClearSlab expected = clearSlab(1.63);
    SlabWalkSettings settings;
    settings.paths = 8000;
    for (double dentine : {0.0, 2.0}) {
        const SlabResponse r = simulateSlab(clear, 0.7, dentine, settings);
        EXPECT_NEAR(r.transmitted, expected.transmitted, 0.006) << dentine;
        EXPECT_NEAR(r.reflected(), expected.reflected, 0.003) << dentine;
        // The only reflection inside a clear pane is at its back face: with a middle layer, all
        // of it has crossed that layer.
        if (dentine > 0.0) {
            EXPECT_EQ(r.reflected_enamel, 0.0);
        }
    }
}

TEST(LayeredSlab, WithoutAbsorptionEveryEnteringPhotonLeaves) {
    // The white furnace: what crosses the front face comes out of one face or the other.
    SlabChannel white = tableOneGreen();
    white.enamel_sigma_a = white.dentine_sigma_a = 0.0;
    SlabWalkSettings settings;
    settings.paths = 4000;
    settings.enamel_similarity_g = 0.9;
    settings.dentine_similarity_g = 0.8;
    for (bool saliva : {false, true}) {
        white.saliva = saliva;
        const double entering = frontFaceDiffuseTransmittance(white);
        for (auto [e, d] : {std::pair{0.3, 0.0}, std::pair{1.0, 1.0}, std::pair{2.0, 3.0}}) {
            const SlabResponse r = simulateSlab(white, e, d, settings);
            EXPECT_NEAR(r.reflected() + r.transmitted, entering, 2e-3 * entering) << e << " " << d << " saliva " << saliva;
        }
    }
    EXPECT_NEAR(frontFaceDiffuseTransmittance(tableOneGreen()), 1.0 - 0.1105, 2e-3);  // 1 - F_dr of glass at 1.63
}

TEST(LayeredSlab, TheSimilarityWalkAgreesWithTheFullPhaseFunction) {
    // The tables walk enamel thicker than 0.6 mm at g* = 0.8 and dentine at 0.5 (the same reduced
    // scattering), in under half the steps of the layers' own g (0.96, 0.93): every share within 4%
    // of the walk with Table 1's own g, and the ball's whole light within 2%. (The steps saved buy
    // paths: what the tables hold is nearer the truth with twice the paths than with the phase
    // function's last percent.)
    const SlabChannel o = tableOneGreen();
    SlabWalkSettings exact;
    exact.paths = 6000;
    for (auto [e, d] : {std::pair{0.25, 0.0}, std::pair{0.7, 0.0}, std::pair{1.0, 8.0}}) {
        SlabWalkSettings similar = tableWalkSettings(6000, e);
        const SlabResponse a = simulateSlab(o, e, d, exact), b = simulateSlab(o, e, d, similar);
        EXPECT_NEAR(b.reflected(), a.reflected(), 0.04 * a.reflected()) << e << " " << d;
        if (d == 0.0) {
            EXPECT_NEAR(b.transmitted, a.transmitted, 0.04 * a.transmitted);
        }
    }
    const BallResponse a = simulateBall(o, 1.3, 6.0, exact), b = simulateBall(o, 1.3, 6.0, tableWalkSettings(6000, 1.3));
    auto total = [](const BallResponse& r) { return r.near_enamel.share + r.near_dentine.share + r.far.share; };
    EXPECT_NEAR(total(b), total(a), 0.02 * total(a));
}

TEST(LayeredSlab, EnamelOverDentineBehavesAsATooth) {
    const SlabChannel o = tableOneGreen();
    SlabWalkSettings settings;
    settings.paths = 4000;
    settings.enamel_similarity_g = 0.9;
    settings.dentine_similarity_g = 0.8;
    const SlabResponse thin = simulateSlab(o, 0.3, 8.0, settings), thick = simulateSlab(o, 2.0, 8.0, settings);
    // More enamel over the dentine: more of the light comes back from the enamel, less from the
    // dentine (figure 7 of the paper), and nothing gets through 8 mm of dentine.
    EXPECT_GT(thick.reflected_enamel, 3.0 * thin.reflected_enamel);
    EXPECT_LT(thick.reflected_dentine, 0.8 * thin.reflected_dentine);
    EXPECT_LT(thick.transmitted, 1e-4);
    // All enamel, thin: an edge passes most of the light.
    const SlabResponse edge = simulateSlab(o, 0.25, 0.0, settings);
    EXPECT_GT(edge.transmitted, 0.5);
    EXPECT_EQ(edge.reflected_dentine, 0.0);
    // Light that comes back leaves mostly within a few millimetres of where it entered.
    const std::vector<double> rings = slabExitProfile(o, 1.0, 10.0, 20, settings);
    double within = 0.0, total = 0.0;
    for (std::size_t i = 0; i < rings.size(); ++i) {
        total += rings[i];
        if (i < 6) within += rings[i];  // 3 mm
    }
    EXPECT_NEAR(total, 1.0, 1e-9);
    EXPECT_GT(within, 0.6);
}

TEST(LayeredTransportTable, ReadsItsOwnSamplesAndTheirMeans) {
    Material m = Material::paperDefaults();
    TransportTableSettings settings;
    settings.paths = 256;
    settings.profile_paths = 1024;
    const LayeredTransportTable table = buildLayeredTransportTable(m, settings);
    for (int j : {0, 3, LayeredTransportTable::dentine_samples - 1})
        for (int i : {1, 5, LayeredTransportTable::enamel_samples - 1}) {
            const auto entry = table.lookUp(LayeredTransportTable::enamelAt(i), LayeredTransportTable::dentineAt(j));
            const int k = j * LayeredTransportTable::enamel_samples + i;
            EXPECT_NEAR(entry.reflected_dentine.g, table.reflected_dentine[k].g, 1e-6);
            EXPECT_NEAR(entry.transmitted.b, table.transmitted[k].b, 1e-6);
        }
    for (int j : {0, 2, LayeredTransportTable::radius_samples - 1})
        for (int i : {1, 6}) {
            const auto ball = table.lookUpBall(LayeredTransportTable::enamelAt(i), LayeredTransportTable::radiusAt(j));
            const int k = j * LayeredTransportTable::enamel_samples + i;
            for (int part = 0; part < 9; ++part) EXPECT_NEAR(ball[part].r, table.ball[part][k].r, 1e-6) << part;
        }
    // Blue scatters most in enamel: an all-enamel edge sends back more blue and passes more red
    // (the opalescence of section 4: blue back, amber through).
    const auto edge = table.lookUp(0.4, 0.0);
    EXPECT_GT(edge.reflected_enamel.b, 1.3 * edge.reflected_enamel.r);
    EXPECT_GT(edge.transmitted.r, 1.1 * edge.transmitted.b);
    // The taps' weights are shares: they sum to 1 per channel, and lie inside the kernel.
    for (int c = 0; c < 3; ++c) {
        double sum = 0.0;
        for (const glm::vec3& w : table.tap_weight) sum += w[c];
        EXPECT_NEAR(sum, 1.0, 1e-5);
    }
    for (const glm::vec2& offset : table.tap_offset_mm) EXPECT_LT(std::hypot(offset.x, offset.y), table.kernel_radius_mm);
}

TEST(LayeredSlab, ABallIsBrighterThanASlabAndItsLightComesFromNearby) {
    // The path tracer (shared/tools/refrender) under uniform light, radiance along the normal,
    // green: a slab of 1 mm enamel over 3 mm dentine 0.241, a 6 mm ball with 1.3 mm of enamel
    // 0.355. The walk must see the same curvature effect (within its few percent of the path
    // tracer) and put it in the right parts.
    const SlabChannel o = tableOneGreen();
    const SlabWalkSettings settings = tableWalkSettings(6000, 1.3);
    const BallResponse ball = simulateBall(o, 1.3, 6.0, settings);
    const SlabResponse slab = simulateSlab(o, 1.3, 8.0, settings);
    const double ball_total = ball.near_enamel.share + ball.near_dentine.share + ball.far.share;
    EXPECT_GT(ball_total, 1.35 * slab.reflected());
    // Normal radiance under uniform light: F + share (1 - F) / (1 - F_diffuse).
    const double f = fresnelReflectance(1.0, 1.0, 1.63);
    EXPECT_NEAR(f + ball_total * (1.0 - f) / frontFaceDiffuseTransmittance(o), 0.355, 0.03);
    // Light that leaves near where it entered sees the same light: <P1> near 1 on the near side,
    // negative on the far side; and little comes round from the far side.
    EXPECT_GT(ball.near_enamel.p1, 0.6);
    EXPECT_GT(ball.near_dentine.p1, 0.5);
    EXPECT_LT(ball.far.p1, 0.0);
    EXPECT_LT(ball.far.share, 0.2 * ball_total);
    // A ball far larger than the light's reach is a slab: within 8% (a 6 mm ball is 35% above
    // it). At 6,000 paths the two walks' noise is a few percent; at 40,000 the 64 mm ball is 3-5%
    // brighter than 1.3 mm of enamel over 8 mm of dentine, whichever phase function.
    const BallResponse flat = simulateBall(o, 1.3, 64.0, settings);
    EXPECT_NEAR(flat.near_enamel.share + flat.near_dentine.share + flat.far.share, slab.reflected(), 0.08 * slab.reflected());
    EXPECT_GT(flat.near_dentine.p1, 0.95);
}

TEST(LayeredTransportTable, AViewportGetsItsTableWithoutWaitingAndTheSameTableAsAWaitingRender) {
    // A material nobody asked for before, in a cache of the test's own.
    const std::filesystem::path cache = std::filesystem::temp_directory_path() / ("opal-transport-" + std::to_string(::getpid()));
    std::filesystem::remove_all(cache);
    ::setenv("OPAL_CACHE_DIR", cache.c_str(), 1);
    Material m = Material::paperDefaults();
    m.enamel.sigma_s *= 0.93;
    EXPECT_FALSE(layeredTransportTableReady(m));
    EXPECT_FALSE(layeredTransportTableIfReady(m)) << "the walk takes seconds: not at once";
    std::optional<LayeredTransportTable> ready;
    for (int tries = 0; tries < 1200 && !ready; ++tries) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        ready = layeredTransportTableIfReady(m);
    }
    ASSERT_TRUE(ready) << "the background walk never finished";
    EXPECT_TRUE(layeredTransportTableReady(m));
    // The same walk as the waiting call, read back from the disk cache bit for bit.
    const LayeredTransportTable walked = buildLayeredTransportTable(m);
    EXPECT_EQ(ready->reflected_dentine, walked.reflected_dentine);
    EXPECT_EQ(ready->ball[4], walked.ball[4]);
    EXPECT_TRUE(std::filesystem::exists(cache / "transport"));
    ::unsetenv("OPAL_CACHE_DIR");
    std::filesystem::remove_all(cache);
}

TEST(LayeredSlab, TheExitSpreadKeepsTheExitanceAndTakesTheMeanCosine) {
    const SlabChannel o = tableOneGreen();
    const std::array<double, 3> m = frontFaceMoments(o);
    // The front face's transmittance alone, T / T_diffuse, is the spread of mean cosine M2 / M1.
    const ExitSpread plain = exitSpread(m, m[1] / m[0]);
    EXPECT_NEAR(plain.a, 1.0 / frontFaceDiffuseTransmittance(o), 1e-3);
    EXPECT_NEAR(plain.b, 0.0, 1e-9);
    for (double mean : {0.55, 0.7, 0.75}) {
        const ExitSpread s = exitSpread(m, mean);
        double exitance = 0.0, second = 0.0;
        constexpr int steps = 4000;
        for (int i = 0; i < steps; ++i) {
            const double mu = (i + 0.5) / steps, spread = frontFaceTransmittance(o, mu) * (s.a + s.b * mu);
            EXPECT_GE(s.a + s.b * mu, -1e-9);
            exitance += 2.0 * spread * mu / steps;
            second += 2.0 * spread * mu * mu / steps;
        }
        EXPECT_NEAR(exitance, 1.0, 2e-3) << mean;
        EXPECT_NEAR(second / exitance, mean, 2e-3) << mean;
    }
    // Past what a positive spread can give: the nearer end.
    EXPECT_NEAR(exitSpread(m, 0.99).a, 0.0, 1e-9);
    // Forward-scattering enamel leaves the ball more at a slant than T alone spreads it, and
    // without absorption the ball's light, all of it together, leaves as T spreads it (every
    // direction of a white furnace is as bright).
    const BallResponse ball = simulateBall(o, 1.3, 6.0, tableWalkSettings(20000, 1.3));
    EXPECT_LT(ball.near_enamel.exit_cosine, m[1] / m[0] - 0.01);
    SlabChannel white = o;
    white.enamel_sigma_a = white.dentine_sigma_a = 0.0;
    const BallResponse furnace = simulateBall(white, 1.3, 6.0, tableWalkSettings(20000, 1.3));
    const BallPart* parts[3] = {&furnace.near_enamel, &furnace.near_dentine, &furnace.far};
    double share = 0.0, cosine = 0.0;
    for (const BallPart* part : parts) share += part->share, cosine += part->share * part->exit_cosine;
    EXPECT_NEAR(cosine / share, m[1] / m[0], 0.005);
}
