#include "StainPass.h"

#include <opal/render/GpuScene.h>

#include <QOpenGLFunctions_4_5_Core>

#include <string>

namespace opal::stains {

// The optical depths are estimates that look right next to photographs of stained teeth, not
// measurements: the film's absorption rises towards the blue, as the tannins' and tar's do.
// Tobacco is darker: about 0.5, 0.8, 1.3.
const EffectParameter& severityParameter() {
    static const EffectParameter p{"stains.severity", {0.7}, 0.0, 1.0, "how much stain: 0 none, 1 the optical depth in full"};
    return p;
}
const EffectParameter& opticalDepthParameter() {
    static const EffectParameter p{"stains.optical_depth", {0.15, 0.40, 0.90}, 0.0, 10.0,
                                   "the film's optical depth at full stain, R,G,B (coffee or tea)"};
    return p;
}
const EffectParameter& marginParameter() {
    static const EffectParameter p{"stains.margin", {0.0}, 0.0, 0.9,
                                   "where the gum line is, as a share of the tooth's height: 0 for a crown scan, "
                                   "about 0.4 for a whole tooth with roots"};
    return p;
}
const EffectParameter& cervicalBandParameter() {
    static const EffectParameter p{"stains.cervical_band", {0.4}, 0.01, 1.0,
                                   "how far up the tooth the stain reaches from the margin (share of its height)"};
    return p;
}
const EffectParameter& overallParameter() {
    static const EffectParameter p{"stains.overall", {0.1}, 0.0, 1.0, "stain everywhere, besides the cervical band"};
    return p;
}
const EffectParameter& patchinessParameter() {
    static const EffectParameter p{"stains.patchiness", {0.5}, 0.0, 1.0, "0: an even film; 1: patches"};
    return p;
}
const EffectParameter& patchSizeParameter() {
    static const EffectParameter p{"stains.patch_size_mm", {1.0}, 0.05, 20.0, "the size of the patches (mm)"};
    return p;
}

std::vector<EffectParameter> StainPlugin::doParameters() const {
    return {severityParameter(),  opticalDepthParameter(), marginParameter(), cervicalBandParameter(),
            overallParameter(),   patchinessParameter(),   patchSizeParameter()};
}

StainPass::StainPass() : ShaderPass("fullscreen.vert", "stains.frag") {}

PassDeclaration StainPass::doDeclare() const {
    PassDeclaration declaration{"stains",
                                {"aov.saliva_reflection", "aov.enamel_reflection", "enamel.front.position",
                                 "enamel.front.normal", "enamel.map"},
                                {}};
    declaration.modifies = {"radiance"};
    return declaration;
}

void StainPass::doExecute(FrameContext& frame) {
    auto& gl = frame.gl();
    frame.bindTargets({"radiance"});  // the version after this pass
    gl.glDisable(GL_DEPTH_TEST);
    gl.glDisable(GL_BLEND);
    const unsigned program = this->program();
    gl.glUseProgram(program);
    gl.glBindTextureUnit(0, frame.texture("radiance"));  // the version before it
    gl.glBindTextureUnit(1, frame.texture("aov.saliva_reflection"));
    gl.glBindTextureUnit(2, frame.texture("aov.enamel_reflection"));
    gl.glBindTextureUnit(3, frame.texture("enamel.front.position"));
    gl.glBindTextureUnit(4, frame.texture("enamel.front.normal"));
    gl.glBindTextureUnit(5, frame.texture("enamel.map"));

    auto uniform = [&](const char* name) { return gl.glGetUniformLocation(program, name); };
    const EffectSettings& settings = frame.scene().effects;
    const auto depth = settings.value(opticalDepthParameter());
    gl.glUniform3f(uniform("opticalDepth"), float(depth[0]), float(depth[1]), float(depth[2]));
    gl.glUniform1f(uniform("severity"), float(settings.scalar(severityParameter())));
    gl.glUniform1f(uniform("marginHeight"), float(settings.scalar(marginParameter())));
    gl.glUniform1f(uniform("cervicalBand"), float(settings.scalar(cervicalBandParameter())));
    gl.glUniform1f(uniform("overall"), float(settings.scalar(overallParameter())));
    gl.glUniform1f(uniform("patchiness"), float(settings.scalar(patchinessParameter())));
    gl.glUniform1f(uniform("patchSizeMm"), float(settings.scalar(patchSizeParameter())));
    gl.glUniform3fv(uniform("eye"), 1, &frame.eye().x);
    const unsigned terms = frame.settings().shading_terms;
    gl.glUniform1i(uniform("salivaTerm"), (terms & SalivaReflection) != 0);
    gl.glUniform1i(uniform("enamelReflectionTerm"), (terms & EnamelReflection) != 0);
    for (const GpuMesh& mesh : frame.gpuScene().meshes()) {
        if (mesh.tooth_index >= 64) continue;
        const std::string name = "toothThicknessRange[" + std::to_string(mesh.tooth_index) + "]";
        gl.glUniform2f(uniform(name.c_str()), float(mesh.thickness.t_min_mm), float(mesh.thickness.t_max_mm));
    }
    frame.drawFullscreenTriangle();
}

}  // namespace opal::stains
