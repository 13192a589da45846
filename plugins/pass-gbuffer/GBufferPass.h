#pragma once

#include "opal/plugin/RenderPassPlugin.h"
#include "opal/render/ShaderPass.h"

#include <QObject>

namespace opal::passes {

// Writes, for the nearest enamel surface in each pixel, its position (mm, w = coverage) and
// its normal turned towards the viewer (w = tooth index), with depth.
class GBufferPass final : public ShaderPass {
public:
    GBufferPass() : ShaderPass("gbuffer.vert", "gbuffer.frag") {}

private:
    PassDeclaration doDeclare() const override;
    void doExecute(FrameContext& frame) override;
};

class GBufferPassPlugin final : public QObject, public RenderPassPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID OPAL_RENDER_PASS_IID FILE "plugin.json")
    Q_INTERFACES(opal::RenderPassPlugin)

private:
    std::unique_ptr<RenderPass> doCreatePass() const override { return std::make_unique<GBufferPass>(); }
};

}  // namespace opal::passes
