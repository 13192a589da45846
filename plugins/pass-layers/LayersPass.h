#pragma once

#include "opal/plugin/RenderPassPlugin.h"
#include "opal/render/RenderPass.h"

#include <QObject>

namespace opal::passes {

// Pass 1 of the paper (section 3), with multiple render targets:
//  (a) enamel front positions (w = coverage) and normals (w = tooth index), the enamel-to-dentine
//      map (xyz = the dentine position of the same surface point, w = enamel thickness t, eq. 5),
//      enamel back positions and normals;
//  (b) dentine front positions, dentine back positions and normals;
// and the thicknesses in the view direction: "thickness" r = through the whole tooth,
// g = through the dentine. Back surfaces are the farthest ones (depth test GREATER), so a ray's
// thickness spans every layer it crosses. The draws write depth, normals and the map; the
// positions are reconstructed from the depths in a full-screen resolve.
class LayersPass final : public RenderPass {
private:
    PassDeclaration doDeclare() const override;
    Status doInitialise(GpuContext& gpu) override;
    void doExecute(FrameContext& frame) override;
    void doRelease(QOpenGLFunctions_4_5_Core& gl) override;

    unsigned enamel_front_program_ = 0;
    unsigned enamel_back_program_ = 0;
    unsigned dentine_front_program_ = 0;
    unsigned dentine_back_program_ = 0;
    unsigned resolve_program_ = 0;
};

class LayersPassPlugin final : public QObject, public RenderPassPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID OPAL_RENDER_PASS_IID FILE "plugin.json")
    Q_INTERFACES(opal::RenderPassPlugin)

private:
    std::unique_ptr<RenderPass> doCreatePass() const override { return std::make_unique<LayersPass>(); }
};

}  // namespace opal::passes
