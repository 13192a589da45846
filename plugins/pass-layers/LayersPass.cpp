#include "LayersPass.h"

#include <QOpenGLFunctions_4_5_Core>

namespace opal::passes {

PassDeclaration LayersPass::doDeclare() const {
    return {"layers",
            {},
            {{"enamel.front.position", TextureFormat::RGBA32F},
             {"enamel.front.normal", TextureFormat::RGBA16F},
             {"enamel.map", TextureFormat::RGBA32F},
             {"enamel.back.position", TextureFormat::RGBA32F},
             {"enamel.back.normal", TextureFormat::RGBA16F},
             {"dentine.front.position", TextureFormat::RGBA32F},
             {"dentine.back.position", TextureFormat::RGBA32F},
             {"dentine.back.normal", TextureFormat::RGBA16F},
             {"thickness", TextureFormat::RG32F},
             {"depth.enamel.front", TextureFormat::Depth32F},
             {"depth.enamel.back", TextureFormat::Depth32F},
             {"depth.dentine.front", TextureFormat::Depth32F},
             {"depth.dentine.back", TextureFormat::Depth32F}}};
}

Status LayersPass::doInitialise(GpuContext& gpu) {
    auto enamel = gpu.shaders.buildProgram(gpu.gl, "layers_enamel.vert", "layers_surface.frag");
    if (!enamel) return makeError(enamel.error());
    enamel_program_ = *enamel;
    auto dentine = gpu.shaders.buildProgram(gpu.gl, "layers_dentine.vert", "layers_surface.frag");
    if (!dentine) return makeError(dentine.error());
    dentine_program_ = *dentine;
    auto thickness = gpu.shaders.buildProgram(gpu.gl, "fullscreen.vert", "layers_thickness.frag");
    if (!thickness) return makeError(thickness.error());
    thickness_program_ = *thickness;
    return Status::success();
}

namespace {
void clearTargets(QOpenGLFunctions_4_5_Core& gl, int colour_targets, float depth) {
    const float zero[4] = {0.f, 0.f, 0.f, 0.f};
    for (int i = 0; i < colour_targets; ++i) gl.glClearBufferfv(GL_COLOR, i, zero);
    gl.glClearBufferfv(GL_DEPTH, 0, &depth);
}
}  // namespace

void LayersPass::doExecute(FrameContext& frame) {
    auto& gl = frame.gl();
    const glm::mat4 view_projection = frame.projection() * frame.view();
    gl.glEnable(GL_DEPTH_TEST);
    gl.glDisable(GL_CULL_FACE);
    gl.glDepthMask(GL_TRUE);

    // The scans' winding is outward (the importer orients closed parts), so a closed surface's
    // nearest layer is front-facing and its farthest back-facing: culling the other half halves
    // the fragments of every draw. The winding convention is counter-clockwise.
    // Draws into the bound targets the nearest surface (depth cleared to 1, LESS) or the farthest
    // (cleared to 0, GREATER).
    auto drawSurfaces = [&](unsigned program, int colour_targets, bool dentine, bool farthest) {
        clearTargets(gl, colour_targets, farthest ? 0.f : 1.f);
        gl.glDepthFunc(farthest ? GL_GREATER : GL_LESS);
        gl.glUseProgram(program);
        gl.glUniformMatrix4fv(gl.glGetUniformLocation(program, "viewProjection"), 1, GL_FALSE, &view_projection[0][0]);
        const int tooth_index = gl.glGetUniformLocation(program, "toothIndex");
        gl.glCullFace(farthest ? GL_FRONT : GL_BACK);
        for (const GpuMesh& mesh : frame.gpuScene().meshes()) {
            const int count = dentine ? mesh.dentine_index_count : mesh.index_count;
            if (count == 0) continue;
            if (dentine ? mesh.dentine_closed : mesh.enamel_closed) gl.glEnable(GL_CULL_FACE);
            else gl.glDisable(GL_CULL_FACE);
            gl.glUniform1f(tooth_index, static_cast<float>(mesh.tooth_index));
            gl.glBindVertexArray(dentine ? mesh.dentine_vertex_array : mesh.vertex_array);
            gl.glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
        }
        gl.glDisable(GL_CULL_FACE);
    };

    // (a) The enamel: nearest surface, then farthest.
    frame.bindTargets({"enamel.front.position", "enamel.front.normal", "enamel.map"}, "depth.enamel.front");
    drawSurfaces(enamel_program_, 3, false, false);
    frame.bindTargets({"enamel.back.position", "enamel.back.normal"}, "depth.enamel.back");
    drawSurfaces(enamel_program_, 2, false, true);

    // (b) The dentine, the same two ways.
    frame.bindTargets({"dentine.front.position"}, "depth.dentine.front");
    drawSurfaces(dentine_program_, 1, true, false);
    frame.bindTargets({"dentine.back.position", "dentine.back.normal"}, "depth.dentine.back");
    drawSurfaces(dentine_program_, 2, true, true);
    gl.glDepthFunc(GL_LESS);
    gl.glDisable(GL_DEPTH_TEST);

    // Thicknesses in the view direction, from the four surfaces.
    frame.bindTargets({"thickness"});
    gl.glUseProgram(thickness_program_);
    gl.glBindTextureUnit(0, frame.texture("enamel.front.position"));
    gl.glBindTextureUnit(1, frame.texture("enamel.back.position"));
    gl.glBindTextureUnit(2, frame.texture("dentine.front.position"));
    gl.glBindTextureUnit(3, frame.texture("dentine.back.position"));
    frame.drawFullscreenTriangle();
}

void LayersPass::doRelease(QOpenGLFunctions_4_5_Core& gl) {
    for (unsigned* program : {&enamel_program_, &dentine_program_, &thickness_program_}) {
        if (*program) gl.glDeleteProgram(*program);
        *program = 0;
    }
}

}  // namespace opal::passes
