#pragma once
// A GL test fixture: an offscreen OpenGL 4.5 context, the bundled plugins, the studio
// environment and a scene to render through the real pipeline.

#include "TestPaths.h"

#include "opal/app/SceneLoading.h"
#include "opal/io/Image.h"
#include "opal/render/OffscreenContext.h"
#include "opal/render/PipelineFactory.h"

#include <gtest/gtest.h>

namespace opal::test {

class RenderFixture : public ::testing::Test {
protected:
    void SetUp() override {
        auto context = OffscreenContext::create();
        ASSERT_TRUE(context) << context.error();
        context_ = std::move(context).value();
        plugins_.discover({pluginDir()});
        ASSERT_EQ(plugins_.failureCount(), 0u) << plugins_.report();
        auto environment = loadEnvironment(plugins_, sourceDir() / "resources" / "envmaps" / "studio.exr");
        ASSERT_TRUE(environment) << environment.error();
        scene_.environment = std::move(environment).value();
    }

    FloatImage render(const std::string& output, int width, int height, bool alpha = false) {
        FrameSettings settings;
        settings.transparent_background = alpha;
        return render(output, width, height, settings);
    }

    // Renders a frame and reads one of its textures back (top row first).
    FloatImage render(const std::string& output, int width, int height, const FrameSettings& settings) {
        auto renderer = createRenderer(context_->gl(), plugins_);
        EXPECT_TRUE(renderer) << renderer.error();
        if (!renderer) return FloatImage{};
        auto timing = (*renderer)->render(scene_, width, height, settings);
        EXPECT_TRUE(timing) << timing.error();
        auto image = (*renderer)->read(output);
        EXPECT_TRUE(image) << image.error();
        (*renderer)->release();
        return image ? std::move(image).value() : FloatImage{};
    }

    void loadSample(const std::filesystem::path& scan) {
        auto imported = importScans(plugins_, {scan}, scene_.teeth);
        ASSERT_TRUE(imported) << imported.error();
        const Status dentine = buildDentine(plugins_, scene_.teeth);
        ASSERT_TRUE(dentine) << dentine.error();
        applyStandardView(scene_, StandardView::Front, 4.0 / 3.0, scene_.camera);
    }

    std::unique_ptr<OffscreenContext> context_;
    PluginRegistry plugins_;
    Scene scene_;
};

}  // namespace opal::test
