#pragma once
// Assembles a Renderer from the loaded plugins: one pass from every render-pass plugin and the
// first display transform (or the one named).

#include "opal/plugin/PluginRegistry.h"
#include "opal/render/Renderer.h"

#include <memory>
#include <string>
#include <vector>

namespace opal {

struct PipelineChoice {
    std::string display = "sRGB";
    std::string view = "Standard";
    // Render-pass plugins (by id) whose passes stay out, to see what a plugin changes.
    std::vector<std::string> left_out_plugins{};
};

// The first display-transform plugin that offers the display (OpenColorIO's comes before the
// plain sRGB one), or nullptr.
const DisplayTransform* displayTransformFor(const PluginRegistry& plugins, const std::string& display);

Result<std::unique_ptr<Renderer>> createRenderer(QOpenGLFunctions_4_5_Core& gl, const PluginRegistry& plugins,
                                                 const PipelineChoice& choice = {});

// Checks the current context; "OpenGL 4.5 core profile is required; this context is 3.1 (Mesa ...)".
Status checkOpenGlVersion();
std::string openGlRendererString();

}  // namespace opal
