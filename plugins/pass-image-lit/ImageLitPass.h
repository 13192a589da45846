#pragma once

#include "opal/plugin/RenderPassPlugin.h"
#include "opal/render/ShaderPass.h"

#include <QObject>

namespace opal::passes {

// Shades the G-buffer with the environment: the glossy reflection of a smooth dielectric at the
// enamel's index of refraction, over a diffuse body lit by the environment's irradiance.
class ImageLitPass final : public ShaderPass {
public:
    ImageLitPass() : ShaderPass("fullscreen.vert", "image_lit.frag") {}

private:
    PassDeclaration doDeclare() const override;
    void doExecute(FrameContext& frame) override;
};

class ImageLitPassPlugin final : public QObject, public RenderPassPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID OPAL_RENDER_PASS_IID FILE "plugin.json")
    Q_INTERFACES(opal::RenderPassPlugin)

private:
    std::unique_ptr<RenderPass> doCreatePass() const override { return std::make_unique<ImageLitPass>(); }
};

}  // namespace opal::passes
