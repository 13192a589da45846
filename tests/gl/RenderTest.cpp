// Renders through the real plugins and the real shaders on llvmpipe, and compares the result
// with a checked-in reference image (OPAL_UPDATE_REFERENCES=1 rewrites the references).

#include "RenderFixture.h"

#include "opal/app/SceneLoading.h"
#include "opal/io/Image.h"
#include "opal/plugin/DisplayTransform.h"
#include "opal/render/GpuScene.h"
#include "opal/render/OffscreenContext.h"
#include "opal/render/PipelineFactory.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <QOpenGLFunctions_4_5_Core>

#include <gtest/gtest.h>

#include <cstdlib>

using namespace opal;
using namespace opal::test;

class RenderTest : public RenderFixture {
protected:
    void expectMatchesReference(const std::string& name, const std::filesystem::path& scan);
};

void RenderTest::expectMatchesReference(const std::string& name, const std::filesystem::path& scan) {
    loadSample(scan);
    FloatImage image = render(display_output, 320, 240);
    ASSERT_EQ(image.width, 320);
    const auto reference = sourceDir() / "tests" / "references" / (name + ".png");
    const auto actual = buildDir() / "tests" / (name + ".actual.png");
    ASSERT_TRUE(writeImage(actual, image));
    if (std::getenv("OPAL_UPDATE_REFERENCES")) {
        ASSERT_TRUE(writeImage(reference, image));
        GTEST_SKIP() << "reference rewritten: " << reference;
    }
    OIIO::ImageBuf expected(reference.string()), got(actual.string());
    ASSERT_TRUE(expected.read()) << expected.geterror();
    ASSERT_TRUE(got.read());
    // Rasterisation may differ by a pixel along silhouettes between Mesa versions; shading
    // must not. Fail: more than 0.5% of pixels off by more than 8/255, or any mean drift.
    const auto comparison = OIIO::ImageBufAlgo::compare(got, expected, 8.0f / 255.0f, 0.5f / 255.0f);
    const double total = 320.0 * 240.0 * 4.0;
    EXPECT_LT(comparison.nfail / total, 0.005) << "pixels off: " << comparison.nfail << ", max error " << comparison.maxerror
                                              << " at " << comparison.maxx << "," << comparison.maxy << "; see " << actual;
    EXPECT_LT(comparison.meanerror, 1.0 / 255.0);
}

TEST_F(RenderTest, TheBundledMolarMatchesItsReferenceImage) { expectMatchesReference("molar_front_320x240", sampleMolar()); }

TEST_F(RenderTest, TheBundledIncisorMatchesItsReferenceImage) {
    expectMatchesReference("incisor_front_320x240", sampleIncisor());
}

TEST_F(RenderTest, CoverageAndRadianceAreWhereTheToothIs) {
    loadSample(sampleMolar());
    FloatImage radiance = render(radiance_output, 160, 120);
    ASSERT_EQ(radiance.width, 160);
    std::size_t covered = 0;
    for (int y = 0; y < radiance.height; ++y)
        for (int x = 0; x < radiance.width; ++x)
            if (radiance.at(x, y, 3) > 0.5f) {
                ++covered;
                ASSERT_GT(radiance.at(x, y, 0) + radiance.at(x, y, 1) + radiance.at(x, y, 2), 0.f) << x << "," << y;
            }
    // The fitted molar covers a sizeable part of the frame, but not all of it.
    const double fraction = static_cast<double>(covered) / (160 * 120);
    EXPECT_GT(fraction, 0.08);
    EXPECT_LT(fraction, 0.6);
    // The corners are background.
    EXPECT_EQ(radiance.at(0, 0, 3), 0.f);
    EXPECT_EQ(radiance.at(159, 119, 3), 0.f);

    FloatImage transparent = render(display_output, 160, 120, /*alpha=*/true);
    EXPECT_EQ(transparent.at(0, 0, 3), 0.f);
    EXPECT_EQ(transparent.at(80, 60, 3), radiance.at(80, 60, 3) > 0.5f ? 1.f : 0.f);
}

TEST_F(RenderTest, TheDisplayShaderMatchesTheDisplayTransformOnTheCpu) {
    // A scene with no teeth shows only the background, a vertical ramp between two known
    // colours: compare each row with the CPU transform of the same linear value.
    const DisplayTransform& transform = *plugins_.displayTransforms().front();
    FrameSettings settings;
    auto renderer = createRenderer(context_->gl(), plugins_);
    ASSERT_TRUE(renderer) << renderer.error();
    ASSERT_TRUE((*renderer)->render(scene_, 4, 64, settings));
    auto image = (*renderer)->read(display_output);
    ASSERT_TRUE(image);
    for (int y = 0; y < 64; ++y) {
        const float v = 1.0f - (y + 0.5f) / 64.0f;  // top row is the top of the ramp
        const glm::vec3 linear = glm::mix(settings.background_bottom, settings.background_top, v);
        const glm::vec3 expected = transform.apply("sRGB", "Standard", linear);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(image->at(1, y, c), expected[c], 1.0f / 255.0f) << "row " << y;
    }
    (*renderer)->release();
}

TEST_F(RenderTest, AShaderErrorNamesTheGlslFileAndLine) {
    const auto dir = scratchDir("broken-shaders");
    {
        std::ofstream broken(dir / "tooth_shading.frag");
        broken << "// a comment\n#include \"include/fresnel.glsl\"\nout vec4 radiance;\nvoid main() {\n    radiance = vec4(undefinedThing);\n}\n";
    }
    ShaderLibrary shaders;
    shaders.setOverrideDirectory(dir);
    auto program = shaders.buildProgram(context_->gl(), "fullscreen.vert", "tooth_shading.frag");
    ASSERT_FALSE(program);
    EXPECT_NE(program.error().find("GLSL compile error in tooth_shading.frag"), std::string::npos) << program.error();
    EXPECT_NE(program.error().find("tooth_shading.frag:5"), std::string::npos) << program.error();
    EXPECT_NE(program.error().find("undefinedThing"), std::string::npos) << program.error();
}

TEST_F(RenderTest, EverySharedScanRendersFramedAndNotBlank) {
    OPAL_SKIP_WITHOUT_SHARED_SCANS();
    // Framing and coverage, not the light: the walk through each scan's shape at draft quality.
    ::setenv("OPAL_SURFACE_TRANSPORT", "draft", 1);
    struct Restore {
        ~Restore() { ::unsetenv("OPAL_SURFACE_TRANSPORT"); }
    } restore;
    for (const auto& entry : std::filesystem::directory_iterator(sharedScansDir())) {
        const std::string extension = entry.path().extension().string();
        if (extension != ".stl" && extension != ".ply" && extension != ".obj") continue;
        SCOPED_TRACE(entry.path().filename().string());
        scene_.teeth.clear();
        loadSample(entry.path());
        for (const StandardView view : {StandardView::Front, StandardView::Occlusal}) {
            applyStandardView(scene_, view, 4.0 / 3.0, scene_.camera);
            FloatImage radiance = render(radiance_output, 160, 120);
            ASSERT_EQ(radiance.width, 160);
            std::size_t covered = 0, lit = 0;
            int min_x = 160, max_x = -1, min_y = 120, max_y = -1;
            for (int y = 0; y < 120; ++y)
                for (int x = 0; x < 160; ++x) {
                    if (radiance.at(x, y, 3) < 0.5f) continue;
                    ++covered;
                    lit += radiance.at(x, y, 0) + radiance.at(x, y, 1) + radiance.at(x, y, 2) > 0.05f;
                    min_x = std::min(min_x, x), max_x = std::max(max_x, x);
                    min_y = std::min(min_y, y), max_y = std::max(max_y, y);
                }
            // Framed: a good part of the frame is tooth, and none of it touches the border.
            EXPECT_GT(covered, 160u * 120u / 50u);
            EXPECT_GT(lit, covered * 9 / 10) << "the tooth is lit, not black";
            EXPECT_GT(min_x, 0);
            EXPECT_LT(max_x, 159);
            EXPECT_GT(min_y, 0);
            EXPECT_LT(max_y, 119);
        }
    }
}

// The layers behind the nearest enamel come from clustered copies past the triangle budget
// (GpuScene.h). With the budget at a quarter of the bundled molar's triangles (the ratio of the
// default budget to a 250k-triangle scan), the copies are about that size and the image is the
// one drawn from the meshes themselves, to within the error the golden images allow.
TEST_F(RenderTest, HiddenLayersPastTheBudgetAreDrawnFromClusteredCopiesWithTheSameImage) {
    loadSample(sampleMolar());
    const int budget = 4000;
    GpuScene clustered, full;
    clustered.update(context_->gl(), scene_, budget);
    full.update(context_->gl(), scene_, 0);
    ASSERT_EQ(clustered.meshes().size(), 1u);
    const GpuMesh& coarse = clustered.meshes()[0];
    const GpuMesh& exact = full.meshes()[0];
    EXPECT_GT(exact.index_count / 3, 14000);
    EXPECT_EQ(coarse.index_count, exact.index_count);  // the nearest enamel is the scan itself
    EXPECT_NE(coarse.far_enamel_vertex_array, coarse.vertex_array);
    EXPECT_GT(coarse.far_enamel_index_count / 3, budget / 3);
    EXPECT_LT(coarse.far_enamel_index_count / 3, budget * 2);
    EXPECT_GT(coarse.dentine_index_count / 3, budget / 3);
    EXPECT_LT(coarse.dentine_index_count / 3, budget * 2);
    EXPECT_EQ(coarse.dentine_source_triangles, exact.dentine_index_count / 3);
    EXPECT_EQ(exact.far_enamel_vertex_array, exact.vertex_array);
    EXPECT_EQ(exact.far_enamel_index_count, exact.index_count);
    clustered.release();
    full.release();

    FrameSettings settings;
    settings.hidden_layer_triangle_budget = budget;
    const FloatImage drawn_clustered = render(display_output, 320, 240, settings);
    settings.hidden_layer_triangle_budget = 0;
    const FloatImage drawn_full = render(display_output, 320, 240, settings);
    ASSERT_EQ(drawn_clustered.pixels.size(), drawn_full.pixels.size());
    std::size_t off = 0;
    double sum = 0.0;
    for (std::size_t i = 0; i < drawn_full.pixels.size(); ++i) {
        const double error = std::abs(drawn_clustered.pixels[i] - drawn_full.pixels[i]);
        sum += error;
        off += error > 8.0 / 255.0;
    }
    EXPECT_LT(double(off) / double(drawn_full.pixels.size()), 0.002) << off << " values off by more than 8/255";
    EXPECT_LT(sum / double(drawn_full.pixels.size()), 0.25 / 255.0);
}
