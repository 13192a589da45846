#include "GBufferPass.h"

#include <QOpenGLFunctions_4_5_Core>

namespace opal::passes {

PassDeclaration GBufferPass::doDeclare() const {
    return {"gbuffer",
            {},
            {{"enamel.front.position", TextureFormat::RGBA32F},
             {"enamel.front.normal", TextureFormat::RGBA16F},
             {"depth", TextureFormat::Depth32F}}};
}

void GBufferPass::doExecute(FrameContext& frame) {
    auto& gl = frame.gl();
    frame.bindTargets({"enamel.front.position", "enamel.front.normal"}, "depth");
    const float zero[4] = {0.f, 0.f, 0.f, 0.f};
    gl.glClearBufferfv(GL_COLOR, 0, zero);
    gl.glClearBufferfv(GL_COLOR, 1, zero);
    gl.glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0);
    gl.glEnable(GL_DEPTH_TEST);
    gl.glDepthFunc(GL_LESS);
    gl.glDisable(GL_CULL_FACE);
    gl.glUseProgram(program());
    const glm::mat4 view_projection = frame.projection() * frame.view();
    gl.glUniformMatrix4fv(gl.glGetUniformLocation(program(), "viewProjection"), 1, GL_FALSE, &view_projection[0][0]);
    const int tooth_index = gl.glGetUniformLocation(program(), "toothIndex");
    for (const GpuMesh& mesh : frame.gpuScene().meshes()) {
        gl.glUniform1f(tooth_index, static_cast<float>(mesh.tooth_index));
        gl.glBindVertexArray(mesh.vertex_array);
        gl.glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
    }
    gl.glDisable(GL_DEPTH_TEST);
}

}  // namespace opal::passes
