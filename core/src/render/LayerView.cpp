#include "opal/render/LayerView.h"

#include "opal/render/ToneMap.h"

#include <QOpenGLFunctions_4_5_Core>

#include <algorithm>
#include <cmath>

namespace opal {

const std::vector<TermName>& shadingTermNames() {
    static const std::vector<TermName> names = {
        {"saliva_reflection", "Saliva reflection"},
        {"enamel_reflection", "Enamel reflection (§2.5)"},
        {"enamel_single", "Enamel single scattering (eq. 3)"},
        {"enamel_multiple", "Enamel multiple scattering (two-flux)"},
        {"dentine_multiple", "Dentine multiple scattering (12-tap dipole)"},
        {"backlit", "Back-lit transmission (eq. 1)"},
        {"dentine_single", "Dentine single scattering"},
    };
    return names;
}

glm::vec3 viridis(double t) {
    const glm::dvec3 c0(0.2777273272234177, 0.005407344544966578, 0.3340998053353061);
    const glm::dvec3 c1(0.1050930431085774, 1.404613529898575, 1.384590162594685);
    const glm::dvec3 c2(-0.3308618287255563, 0.214847559468213, 0.09509516302823659);
    const glm::dvec3 c3(-4.634230498983486, -5.799100973351585, -19.33244095627987);
    const glm::dvec3 c4(6.228269936347081, 14.17993336680509, 56.69055260068105);
    const glm::dvec3 c5(4.776384997670288, -13.74514537774601, -65.35303263337234);
    const glm::dvec3 c6(-5.435455855934631, 4.645852612178535, 26.3124352495832);
    t = std::clamp(t, 0.0, 1.0);
    const glm::dvec3 c = c0 + t * (c1 + t * (c2 + t * (c3 + t * (c4 + t * (c5 + t * c6)))));
    return glm::vec3(glm::clamp(c, 0.0, 1.0));
}

Status LayerViewPresenter::initialise(QOpenGLFunctions_4_5_Core& gl, const ShaderLibrary& shaders) {
    auto program = shaders.buildProgram(gl, "fullscreen.vert", "layer_view.frag");
    if (!program) return makeError("the layer view: " + program.error());
    program_ = *program;
    gl.glCreateVertexArrays(1, &vertex_array_);
    return Status::success();
}

void LayerViewPresenter::draw(QOpenGLFunctions_4_5_Core& gl, const Renderer& renderer, const LayerViewChoice& choice,
                              const glm::vec3& eye, double exposure_stops, unsigned framebuffer, int width, int height,
                              int x_begin) {
    if (!program_ || choice.view == LayerView::Realistic) return;
    gl.glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    gl.glViewport(0, 0, width, height);
    gl.glEnable(GL_SCISSOR_TEST);
    gl.glScissor(x_begin, 0, std::max(width - x_begin, 0), height);
    gl.glDisable(GL_DEPTH_TEST);
    gl.glDisable(GL_BLEND);
    gl.glUseProgram(program_);
    gl.glBindTextureUnit(0, renderer.outputTexture("enamel.front.position"));
    gl.glBindTextureUnit(1, renderer.outputTexture("dentine.front.position"));
    gl.glBindTextureUnit(2, renderer.outputTexture("thickness"));
    gl.glBindTextureUnit(3, renderer.outputTexture("enamel.front.normal"));
    gl.glBindTextureUnit(4, choice.view == LayerView::Term ? renderer.outputTexture("aov." + choice.term) : 0);
    gl.glBindTextureUnit(5, renderer.outputTexture("enamel.front.colour"));
    gl.glBindTextureUnit(6, renderer.outputTexture("enamel.front.chord"));
    const int mode = choice.view == LayerView::EnamelThickness ? 1
                     : choice.view == LayerView::PlainShading  ? 2
                     : choice.view == LayerView::SurfaceColour ? 4
                     : choice.view == LayerView::WallThickness ? 5
                                                               : 3;
    gl.glUniform1i(gl.glGetUniformLocation(program_, "mode"), mode);
    gl.glUniform1f(gl.glGetUniformLocation(program_, "rangeMm"), static_cast<float>(choice.thickness_range_mm));
    gl.glUniform1f(gl.glGetUniformLocation(program_, "wallMinimumMm"), static_cast<float>(choice.wall_minimum_mm));
    gl.glUniform1f(gl.glGetUniformLocation(program_, "exposureScale"), static_cast<float>(std::exp2(exposure_stops)));
    gl.glUniform1f(gl.glGetUniformLocation(program_, "toneMapWhite"), tone_map_white);
    gl.glUniform3fv(gl.glGetUniformLocation(program_, "eye"), 1, &eye.x);
    const glm::vec3 background(0.16f, 0.17f, 0.19f);
    gl.glUniform3fv(gl.glGetUniformLocation(program_, "background"), 1, &background.x);
    gl.glBindVertexArray(vertex_array_);
    gl.glDrawArrays(GL_TRIANGLES, 0, 3);
    gl.glBindVertexArray(0);
    gl.glDisable(GL_SCISSOR_TEST);
}

void LayerViewPresenter::release(QOpenGLFunctions_4_5_Core& gl) {
    if (program_) gl.glDeleteProgram(program_);
    if (vertex_array_) gl.glDeleteVertexArrays(1, &vertex_array_);
    program_ = vertex_array_ = 0;
}

}  // namespace opal
