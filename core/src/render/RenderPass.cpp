#include "opal/render/RenderPass.h"

#include "opal/render/FrameResources.h"

#include <QOpenGLFunctions_4_5_Core>

#include <glm/trigonometric.hpp>

#include <exception>

namespace opal {

Status RenderPass::initialise(GpuContext& gpu) {
    try {
        return doInitialise(gpu);
    } catch (const std::exception& error) {
        return makeError(std::string("threw: ") + error.what());
    } catch (...) {
        return makeError("threw an unknown exception");
    }
}

FrameContext::FrameContext(QOpenGLFunctions_4_5_Core& gl, FrameResources& resources, const Scene& scene,
                           const GpuScene& gpu_scene, const GpuEnvironment& environment,
                           const FrameSettings& settings, int width, int height)
    : gl_(gl), resources_(resources), scene_(scene), gpu_scene_(gpu_scene), environment_(environment),
      settings_(settings), width_(width), height_(height) {
    const double aspect = static_cast<double>(width) / std::max(height, 1);
    view_ = glm::mat4(scene.camera.view());
    projection_ = glm::mat4(scene.camera.projection(aspect));
    eye_ = glm::vec3(scene.camera.eye());
}

unsigned FrameContext::texture(const std::string& name) const {
    return resources_.texture(aliases_ ? aliases_->reading(name) : name);
}

void FrameContext::bindTargets(std::initializer_list<std::string> colour, const std::string& depth) {
    std::vector<std::string> targets;
    for (const std::string& name : colour) targets.push_back(aliases_ ? aliases_->writing(name) : name);
    const std::string depth_target = aliases_ && !depth.empty() ? aliases_->writing(depth) : depth;
    gl_.glBindFramebuffer(GL_FRAMEBUFFER, resources_.framebuffer(targets, depth_target));
    gl_.glViewport(0, 0, width_, height_);
}

void FrameContext::drawFullscreenTriangle() {
    gl_.glBindVertexArray(resources_.emptyVertexArray());
    gl_.glDrawArrays(GL_TRIANGLES, 0, 3);
}

void FrameContext::bindEnvironment(unsigned program) {
    gl_.glBindTextureUnit(8, environment_.radianceTexture());
    gl_.glBindTextureUnit(9, environment_.irradianceTexture());
    gl_.glUniform1f(gl_.glGetUniformLocation(program, "opalEnvironmentRotation"),
                    static_cast<float>(glm::radians(scene_.environment.rotation_degrees)));
}

}  // namespace opal
