#include "opal/render/PipelineFactory.h"

#include "opal/plugin/DisplayTransform.h"
#include "opal/plugin/RenderPassPlugin.h"

#include <QOpenGLContext>
#include <QOpenGLFunctions>

namespace opal {

const DisplayTransform* displayTransformFor(const PluginRegistry& plugins, const std::string& display) {
    for (const DisplayTransform* transform : plugins.displayTransforms()) {
        const auto displays = transform->displays();
        if (std::find(displays.begin(), displays.end(), display) != displays.end()) return transform;
    }
    return nullptr;
}

Result<std::unique_ptr<Renderer>> createRenderer(QOpenGLFunctions_4_5_Core& gl, const PluginRegistry& plugins,
                                                 const PipelineChoice& choice) {
    auto renderer = std::make_unique<Renderer>(gl, ShaderLibrary());
    const auto& left_out = choice.left_out_plugins;
    for (const RenderPassPlugin* plugin : plugins.renderPasses())
        if (std::find(left_out.begin(), left_out.end(), plugins.idOf(plugin)) == left_out.end())
            renderer->addPass(plugin->createPass());
    const DisplayTransform* chosen = displayTransformFor(plugins, choice.display);
    if (!chosen) return makeError("no display-transform plugin offers the display \"" + choice.display + "\"");
    const auto views = chosen->views(choice.display);
    if (std::find(views.begin(), views.end(), choice.view) == views.end()) {
        std::string known;
        for (const auto& view : views) known += (known.empty() ? "" : ", ") + view;
        return makeError("the display \"" + choice.display + "\" has no view \"" + choice.view + "\" (views: " + known + ")");
    }
    if (const Status display = renderer->setDisplayTransform(*chosen, choice.display, choice.view); !display)
        return makeError(display.error());
    const Status initialised = renderer->initialise();
    if (!initialised) return makeError(initialised.error());
    return renderer;
}

std::string openGlRendererString() {
    QOpenGLContext* context = QOpenGLContext::currentContext();
    if (!context) return "no OpenGL context";
    auto* f = context->functions();
    auto text = [&](GLenum name) {
        const auto* value = reinterpret_cast<const char*>(f->glGetString(name));
        return std::string(value ? value : "?");
    };
    return text(GL_RENDERER) + " / OpenGL " + text(GL_VERSION);
}

Status checkOpenGlVersion() {
    QOpenGLContext* context = QOpenGLContext::currentContext();
    if (!context) return makeError("no OpenGL context could be made current");
    const QSurfaceFormat format = context->format();
    const bool core = format.profile() == QSurfaceFormat::CoreProfile;
    if (format.version() < qMakePair(4, 5) || !core || context->isOpenGLES())
        return makeError("Opal needs OpenGL 4.5 (core profile); this context is " +
                         std::to_string(format.majorVersion()) + "." + std::to_string(format.minorVersion()) +
                         (context->isOpenGLES() ? " ES" : core ? " core" : " compatibility") + ": " +
                         openGlRendererString());
    return Status::success();
}

}  // namespace opal
