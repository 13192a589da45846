#pragma once
// Runs Opal's real pipeline headless, for a plugin's own tests: an OpenGL 4.5 context without a
// window, the host's installed plugins plus the ones under test, a bundled scan with its dentine,
// and a frame whose textures can be read back.
//
//   auto harness = opal::sdk::PassHarness::create({.plugin_files = {MY_PLUGIN_FILE}});
//   ASSERT_TRUE(harness) << harness.error();
//   auto radiance = (*harness)->render("radiance");
//   auto without = (*harness)->renderWithout("com.example.stains", "radiance");
//
// Needs a QGuiApplication and an X server, as Opal does (run the test under xvfb-run with
// QT_QPA_PLATFORM=xcb where there is no display); create() makes the application if the test's
// main() did not.

#include "opal/io/Image.h"
#include "opal/plugin/PluginRegistry.h"
#include "opal/render/RenderPass.h"
#include "opal/scene/Scene.h"
#include "opal/util/Result.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace opal {
class OffscreenContext;
}

namespace opal::sdk {

// Where the Opal whose core library this test loaded keeps its plugins and data: an installed
// prefix, an unpacked tarball or Opal's build tree.
std::filesystem::path hostPluginDirectory();
std::filesystem::path hostDataDirectory();

struct HarnessOptions {
    // Plugin libraries to load besides the host's own (the ones under test).
    std::vector<std::filesystem::path> plugin_files;
    bool load_host_plugins = true;
    // Empty: the bundled molar and the bundled studio environment.
    std::filesystem::path scan;
    std::filesystem::path environment;
    // "scaling" is the paper's and builds in milliseconds; "robust" is what Opal shows.
    std::string dentine_method = "scaling";
    StandardView view = StandardView::Front;
    int width = 320;
    int height = 240;
};

class PassHarness {
public:
    static Result<std::unique_ptr<PassHarness>> create(const HarnessOptions& options = {});
    ~PassHarness();

    Scene& scene() { return scene_; }
    const PluginRegistry& plugins() const { return plugins_; }
    // The render graph of the last frame: passes in order, what each reads and writes.
    const std::string& graph() const { return graph_; }

    // Renders a frame with every loaded render pass and reads back a texture by the name the
    // passes use ("radiance", "display", "aov.saliva_reflection", ...), top row first.
    Result<FloatImage> render(const std::string& texture, const FrameSettings& settings = {});
    // The same frame with the passes of one plugin left out: what the plugin changes.
    Result<FloatImage> renderWithout(const std::string& plugin_id, const std::string& texture,
                                     const FrameSettings& settings = {});

private:
    PassHarness() = default;
    Result<FloatImage> renderFrame(const std::string& skipped_plugin, const std::string& texture,
                                   const FrameSettings& settings);

    std::unique_ptr<OffscreenContext> context_;
    PluginRegistry plugins_;
    Scene scene_;
    HarnessOptions options_;
    std::string graph_;
};

}  // namespace opal::sdk
