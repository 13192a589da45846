#include "LayersPass.h"

#include <QOpenGLFunctions_4_5_Core>

namespace opal::passes {

PassDeclaration LayersPass::doDeclare() const {
    return {"layers",
            {},
            {{"enamel.front.position", TextureFormat::RGBA32F},
             {"enamel.front.normal", TextureFormat::RGBA16F},
             {"enamel.map", TextureFormat::RGBA32F},
             {"enamel.front.colour", TextureFormat::RGBA8},
             {"enamel.front.chord", TextureFormat::R32F},
             {"enamel.front.transport.enamel", TextureFormat::RGBA16F},
             {"enamel.front.transport.dentine", TextureFormat::RGBA16F},
             {"enamel.front.transport.far", TextureFormat::RGBA16F},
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
    const std::pair<unsigned*, std::pair<const char*, const char*>> programs[] = {
        {&enamel_front_program_, {"layers_enamel.vert", "layers_enamel_front.frag"}},
        {&enamel_back_program_, {"layers_surface.vert", "layers_normal.frag"}},
        {&dentine_front_program_, {"layers_surface.vert", "layers_depth.frag"}},
        {&dentine_back_program_, {"layers_surface.vert", "layers_normal.frag"}},
        {&resolve_program_, {"fullscreen.vert", "layers_resolve.frag"}},
    };
    for (const auto& [program, sources] : programs) {
        auto built = gpu.shaders.buildProgram(gpu.gl, sources.first, sources.second);
        if (!built) return makeError(built.error());
        *program = *built;
    }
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

    // The scans' winding is outward (the importer orients every part) and the surfaces arrive
    // closed (GpuScene caps their holes), so the nearest layer is front-facing and the farthest
    // back-facing: culling the other half halves the triangles each draw rasterises, and the
    // triangles are what this pass's time grows with. The winding is counter-clockwise.
    // Draws into the bound targets the nearest surface (depth cleared to 1, LESS) or the farthest
    // (cleared to 0, GREATER).
    // The nearest enamel is the scan itself; the layers behind it may be drawn from clustered
    // copies (GpuScene: past kHiddenLayerTriangleBudget triangles).
    auto drawSurfaces = [&](unsigned program, int colour_targets, bool dentine, bool farthest) {
        clearTargets(gl, colour_targets, farthest ? 0.f : 1.f);
        gl.glDepthFunc(farthest ? GL_GREATER : GL_LESS);
        gl.glUseProgram(program);
        gl.glUniformMatrix4fv(gl.glGetUniformLocation(program, "viewProjection"), 1, GL_FALSE, &view_projection[0][0]);
        if (const int eye = gl.glGetUniformLocation(program, "eye"); eye >= 0) gl.glUniform3fv(eye, 1, &frame.eye().x);
        const int tooth_index = gl.glGetUniformLocation(program, "toothIndex");
        gl.glEnable(GL_CULL_FACE);
        gl.glCullFace(farthest ? GL_FRONT : GL_BACK);
        for (const GpuMesh& mesh : frame.gpuScene().meshes()) {
            const int count = dentine ? mesh.dentine_index_count : farthest ? mesh.far_enamel_index_count : mesh.index_count;
            if (count == 0) continue;
            gl.glUniform1f(tooth_index, static_cast<float>(mesh.tooth_index));
            gl.glBindVertexArray(dentine    ? mesh.dentine_vertex_array
                                 : farthest ? mesh.far_enamel_vertex_array
                                            : mesh.vertex_array);
            gl.glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
        }
        gl.glDisable(GL_CULL_FACE);
    };

    // The geometry draws write depth and as few targets as the later passes need: on a software
    // rasteriser their cost grows with the bytes each fragment writes, and it is the only part
    // of the frame that grows with the triangle count.
    // (a) The enamel: nearest surface, then farthest.
    frame.bindTargets({"enamel.front.normal", "enamel.map", "enamel.front.colour", "enamel.front.chord",
                       "enamel.front.transport.enamel", "enamel.front.transport.dentine", "enamel.front.transport.far"},
                      "depth.enamel.front");
    drawSurfaces(enamel_front_program_, 7, false, false);
    frame.bindTargets({"enamel.back.normal"}, "depth.enamel.back");
    drawSurfaces(enamel_back_program_, 1, false, true);

    // (b) The dentine, the same two ways.
    frame.bindTargets({}, "depth.dentine.front");
    drawSurfaces(dentine_front_program_, 0, true, false);
    frame.bindTargets({"dentine.back.normal"}, "depth.dentine.back");
    drawSurfaces(dentine_back_program_, 1, true, true);
    gl.glDepthFunc(GL_LESS);
    gl.glDisable(GL_DEPTH_TEST);

    // Positions from the depths, and the thicknesses in the view direction from the positions.
    // The inverse is taken in double precision: positions a few tenths of a micrometre off would
    // show as noise in the thicknesses.
    const glm::mat4 inverse_view_projection(glm::inverse(glm::dmat4(view_projection)));
    frame.bindTargets({"enamel.front.position", "enamel.back.position", "dentine.front.position",
                       "dentine.back.position", "thickness"});
    gl.glUseProgram(resolve_program_);
    gl.glUniformMatrix4fv(gl.glGetUniformLocation(resolve_program_, "inverseViewProjection"), 1, GL_FALSE,
                          &inverse_view_projection[0][0]);
    gl.glBindTextureUnit(0, frame.texture("depth.enamel.front"));
    gl.glBindTextureUnit(1, frame.texture("depth.enamel.back"));
    gl.glBindTextureUnit(2, frame.texture("depth.dentine.front"));
    gl.glBindTextureUnit(3, frame.texture("depth.dentine.back"));
    frame.drawFullscreenTriangle();
}

void LayersPass::doRelease(QOpenGLFunctions_4_5_Core& gl) {
    for (unsigned* program : {&enamel_front_program_, &enamel_back_program_, &dentine_front_program_,
                              &dentine_back_program_, &resolve_program_}) {
        if (*program) gl.glDeleteProgram(*program);
        *program = 0;
    }
}

}  // namespace opal::passes
