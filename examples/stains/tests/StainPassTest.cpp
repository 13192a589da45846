// The stain pass in Opal's real pipeline, headless, on the bundled molar: through the SDK's
// PassHarness, as any plugin's tests would run.
#include "StainOptics.h"

#include <opal/testing/PassHarness.h>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace opal;

namespace {
constexpr const char* plugin_id = "org.opal.example.stains";

std::unique_ptr<sdk::PassHarness> makeHarness() {
    auto harness = sdk::PassHarness::create({.plugin_files = {STAINS_PLUGIN_FILE}});
    EXPECT_TRUE(harness) << harness.error();
    return harness ? std::move(harness).value() : nullptr;
}

void setEffect(Scene& scene, const PluginRegistry& plugins, const std::string& name, const std::string& value) {
    const auto parameters = plugins.effectParameters();
    const EffectParameter* parameter = findParameter(parameters, name);
    ASSERT_NE(parameter, nullptr) << name;
    ASSERT_TRUE(scene.effects.set(*parameter, value));
}

glm::dvec3 rgb(const FloatImage& image, std::size_t pixel) {
    return {image.pixels[pixel * 4], image.pixels[pixel * 4 + 1], image.pixels[pixel * 4 + 2]};
}
}  // namespace

TEST(StainPass, ModifiesTheShadedRadianceBeforeTheDisplay) {
    auto harness = makeHarness();
    ASSERT_TRUE(harness);
    auto frame = harness->render("radiance");
    ASSERT_TRUE(frame) << frame.error();
    const std::string& graph = harness->graph();
    EXPECT_NE(graph.find("stains: aov.saliva_reflection"), std::string::npos) << graph;
    EXPECT_NE(graph.find("modifies radiance"), std::string::npos) << graph;
    EXPECT_LT(graph.find("tooth-shading:"), graph.find("stains:"));
    EXPECT_LT(graph.find("stains:"), graph.find("display:"));
}

TEST(StainPass, NoStainLeavesTheFrameAsItWas) {
    auto harness = makeHarness();
    ASSERT_TRUE(harness);
    setEffect(harness->scene(), harness->plugins(), "stains.severity", "0");
    auto with = harness->render("radiance");
    auto without = harness->renderWithout(plugin_id, "radiance");
    ASSERT_TRUE(with && without);
    ASSERT_EQ(with->pixels.size(), without->pixels.size());
    for (std::size_t i = 0; i < with->pixels.size(); ++i) ASSERT_EQ(with->pixels[i], without->pixels[i]) << i;
}

// Every pixel of the tooth against StainOptics.cpp, from the unstained frame's own textures.
TEST(StainPass, EveryPixelMatchesTheCpuReference) {
    auto harness = makeHarness();
    ASSERT_TRUE(harness);
    Scene& scene = harness->scene();
    const auto& plugins = harness->plugins();
    setEffect(scene, plugins, "stains.severity", "1");
    setEffect(scene, plugins, "stains.patchiness", "0");
    setEffect(scene, plugins, "stains.overall", "0.2");
    setEffect(scene, plugins, "stains.margin", "0.3");  // the molar has its roots
    setEffect(scene, plugins, "stains.optical_depth", "0.1,0.4,1.2");
    auto stained = harness->render("radiance");
    auto radiance = harness->renderWithout(plugin_id, "radiance");
    auto saliva = harness->renderWithout(plugin_id, "aov.saliva_reflection");
    auto enamel = harness->renderWithout(plugin_id, "aov.enamel_reflection");
    auto position = harness->renderWithout(plugin_id, "enamel.front.position");
    auto normal = harness->renderWithout(plugin_id, "enamel.front.normal");
    auto map = harness->renderWithout(plugin_id, "enamel.map");
    ASSERT_TRUE(stained && radiance && saliva && enamel && position && normal && map);

    const EnamelThickness range = scene.teeth.front().enamelThickness();
    const glm::dvec3 eye = scene.camera.eye();
    const glm::dvec3 depth(0.1, 0.4, 1.2);
    std::size_t compared = 0, cervical = 0;
    double blue_loss = 0.0, red_loss = 0.0;
    for (std::size_t p = 0; p < stained->pixels.size() / 4; ++p) {
        if (radiance->pixels[p * 4 + 3] <= 0.0f || glm::length(rgb(*normal, p)) == 0.0) continue;
        const double t = map->pixels[p * 4 + 3];
        const double height = std::clamp((t - range.t_min_mm) / (range.t_max_mm - range.t_min_mm), 0.0, 1.0);
        const double amount = stains::stainAmount(height, 0.3, 0.4, 0.2);
        const glm::dvec3 x = rgb(*position, p);
        const double mu = std::abs(glm::dot(glm::normalize(rgb(*normal, p)), glm::normalize(eye - x)));
        const glm::dvec3 expected = stains::stainedRadiance(rgb(*radiance, p), rgb(*saliva, p), rgb(*enamel, p), amount * depth, mu);
        const glm::dvec3 got = rgb(*stained, p);
        for (int c = 0; c < 3; ++c)
            ASSERT_NEAR(got[c], expected[c], 2e-3 * std::abs(expected[c]) + 2e-4) << "pixel " << p << " channel " << c;
        ++compared;
        if (height > 0.3 && height < 0.4) {
            ++cervical;
            red_loss += got.r / std::max(rgb(*radiance, p).r, 1e-6);
            blue_loss += got.b / std::max(rgb(*radiance, p).b, 1e-6);
        }
    }
    EXPECT_GT(compared, 5000u) << "the molar should cover much of the frame";
    ASSERT_GT(cervical, 100u);
    EXPECT_LT(blue_loss / cervical, 0.6 * red_loss / cervical) << "the margin should lose much more blue than red";
    EXPECT_GT(red_loss / cervical, 0.5);
}
