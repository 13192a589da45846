#include "DisplayPass.h"

#include "opal/render/ToneMap.h"

#include <QOpenGLFunctions_4_5_Core>

#include <cmath>

namespace opal {

PassDeclaration DisplayPass::doDeclare() const {
    return {"display", {"radiance"}, {{"display", TextureFormat::RGBA8}}};
}

void DisplayPass::doExecute(FrameContext& frame) {
    auto& gl = frame.gl();
    frame.bindTargets({"display"});
    gl.glDisable(GL_DEPTH_TEST);
    gl.glUseProgram(program());
    gl.glBindTextureUnit(0, frame.texture("radiance"));
    const Environment& environment = frame.scene().environment;
    gl.glUniform1f(gl.glGetUniformLocation(program(), "exposureScale"),
                   static_cast<float>(std::exp2(environment.exposure_stops)));
    const FrameSettings& settings = frame.settings();
    gl.glUniform1i(gl.glGetUniformLocation(program(), "transparentBackground"), settings.transparent_background);
    gl.glUniform3fv(gl.glGetUniformLocation(program(), "backgroundTop"), 1, &settings.background_top.x);
    gl.glUniform3fv(gl.glGetUniformLocation(program(), "backgroundBottom"), 1, &settings.background_bottom.x);
    gl.glUniform1i(gl.glGetUniformLocation(program(), "toneMapping"), settings.tone_mapping);
    gl.glUniform1f(gl.glGetUniformLocation(program(), "toneMapWhite"), tone_map_white);
    frame.drawFullscreenTriangle();
}

}  // namespace opal
