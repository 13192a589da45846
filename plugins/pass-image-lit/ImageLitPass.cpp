#include "ImageLitPass.h"

#include <QOpenGLFunctions_4_5_Core>

namespace opal::passes {

PassDeclaration ImageLitPass::doDeclare() const {
    return {"image-lit", {"enamel.front.position", "enamel.front.normal"}, {{"radiance", TextureFormat::RGBA16F}}};
}

void ImageLitPass::doExecute(FrameContext& frame) {
    auto& gl = frame.gl();
    frame.bindTargets({"radiance"});
    gl.glUseProgram(program());
    gl.glBindTextureUnit(0, frame.texture("enamel.front.position"));
    gl.glBindTextureUnit(1, frame.texture("enamel.front.normal"));
    frame.bindEnvironment(program());
    gl.glUniform3fv(gl.glGetUniformLocation(program(), "eye"), 1, &frame.eye().x);
    const Material& material = frame.scene().material;
    // What the eye sees reflected is the outermost interface: air to saliva, or to bare enamel.
    gl.glUniform1f(gl.glGetUniformLocation(program(), "enamelEta"),
                   static_cast<float>(material.saliva ? material.saliva_eta : material.enamel.eta));
    // An ivory body colour (linear Rec.709), a stand-in for the layered model's scattering.
    const float albedo[3] = {0.80f, 0.72f, 0.58f};
    gl.glUniform3fv(gl.glGetUniformLocation(program(), "bodyAlbedo"), 1, albedo);
    // Enamel is smooth: sample two levels below the sharpest, a lobe of a few degrees.
    gl.glUniform1f(gl.glGetUniformLocation(program(), "glossLod"), 2.0f);
    frame.drawFullscreenTriangle();
}

}  // namespace opal::passes
