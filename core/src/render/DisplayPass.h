#pragma once
// The last pass of every frame: scene-linear "radiance" -> exposure -> display transform ->
// "display", over the background (or transparent, where the teeth do not cover the pixel).

#include "opal/render/RenderPass.h"

namespace opal {

class DisplayPass final : public RenderPass {
private:
    PassDeclaration doDeclare() const override;
    Status doInitialise(GpuContext& gpu) override;
    void doExecute(FrameContext& frame) override;
    void doRelease(QOpenGLFunctions_4_5_Core& gl) override;

    unsigned program_ = 0;
};

}  // namespace opal
