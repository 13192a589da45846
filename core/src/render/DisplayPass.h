#pragma once
// The last pass of every frame: scene-linear "radiance" -> exposure -> display transform ->
// "display", over the background (or transparent, where the teeth do not cover the pixel).

#include "opal/render/ShaderPass.h"

namespace opal {

class DisplayPass final : public ShaderPass {
public:
    DisplayPass() : ShaderPass("fullscreen.vert", "display.frag") {}

private:
    PassDeclaration doDeclare() const override;
    void doExecute(FrameContext& frame) override;
};

}  // namespace opal
