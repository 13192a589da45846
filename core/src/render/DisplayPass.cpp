#include "DisplayPass.h"

#include <QOpenGLFunctions_4_5_Core>

#include <cmath>

namespace opal {

PassDeclaration DisplayPass::doDeclare() const {
    return {"display", {"radiance"}, {{"display", TextureFormat::RGBA8}}};
}

Status DisplayPass::doInitialise(GpuContext& gpu) {
    auto program = gpu.shaders.buildProgram(gpu.gl, "fullscreen.vert", "display.frag");
    if (!program) return makeError(program.error());
    program_ = *program;
    return Status::success();
}

void DisplayPass::doExecute(FrameContext& frame) {
    auto& gl = frame.gl();
    frame.bindTargets({"display"});
    gl.glDisable(GL_DEPTH_TEST);
    gl.glUseProgram(program_);
    gl.glBindTextureUnit(0, frame.texture("radiance"));
    const Environment& environment = frame.scene().environment;
    gl.glUniform1f(gl.glGetUniformLocation(program_, "exposureScale"),
                   static_cast<float>(std::exp2(environment.exposure_stops)));
    const FrameSettings& settings = frame.settings();
    gl.glUniform1i(gl.glGetUniformLocation(program_, "transparentBackground"), settings.transparent_background);
    gl.glUniform3fv(gl.glGetUniformLocation(program_, "backgroundTop"), 1, &settings.background_top.x);
    gl.glUniform3fv(gl.glGetUniformLocation(program_, "backgroundBottom"), 1, &settings.background_bottom.x);
    frame.drawFullscreenTriangle();
}

void DisplayPass::doRelease(QOpenGLFunctions_4_5_Core& gl) {
    if (program_) gl.glDeleteProgram(program_);
    program_ = 0;
}

}  // namespace opal
