#include "opal/render/Renderer.h"

#include "DisplayPass.h"
#include "opal/plugin/DisplayTransform.h"

#include <QOpenGLFunctions_4_5_Core>

namespace opal {

Renderer::Renderer(QOpenGLFunctions_4_5_Core& gl, ShaderLibrary shaders)
    : gl_(gl), shaders_(std::move(shaders)), resources_(gl) {
    passes_.push_back(std::make_unique<DisplayPass>());
}

Renderer::~Renderer() { release(); }

void Renderer::addPass(std::unique_ptr<RenderPass> pass) {
    // The display pass stays last in the list; the graph decides the real order.
    passes_.insert(passes_.end() - 1, std::move(pass));
    initialised_ = false;
}

Status Renderer::setDisplayTransform(const DisplayTransform& transform, const std::string& display,
                                     const std::string& view) {
    auto shader = transform.shader(display, view);
    if (!shader) return makeError(shader.error());
    shaders_.setGeneratedFile("display_transform.glsl", shader->glsl);
    initialised_ = false;
    return Status::success();
}

Status Renderer::initialise() {
    release();
    RenderGraph graph;
    for (const auto& pass : passes_) graph.addPass(pass->declaration());
    auto compiled = graph.compile({display_output, radiance_output});
    if (!compiled) return makeError(compiled.error());
    compiled_ = *compiled;
    graph_description_ = graph.describe(compiled_);

    GpuContext gpu{gl_, shaders_};
    active_.clear();
    for (const std::size_t index : compiled_.order) {
        RenderPass& pass = *passes_[index];
        const Status status = pass.initialise(gpu);
        if (!status) return makeError("render pass '" + graph.passes()[index].name + "': " + status.error());
        active_.push_back({&pass, graph.passes()[index].name, index});
    }
    timer_queries_.resize(active_.size());
    gl_.glGenQueries(static_cast<GLsizei>(timer_queries_.size()), timer_queries_.data());
    initialised_ = true;
    return Status::success();
}

std::string Renderer::describeGraph() const { return graph_description_; }

Result<FrameTiming> Renderer::render(const Scene& scene, int width, int height, const FrameSettings& settings) {
    if (!initialised_) return makeError("the renderer is not initialised");
    if (width <= 0 || height <= 0) return makeError("the frame size must be positive");
    gpu_scene_.update(gl_, scene, settings.hidden_layer_triangle_budget, settings.wait_for_material_tables);
    if (const Status environment = gpu_environment_.update(gl_, scene.environment, shaders_); !environment)
        return makeError(environment.error());
    resources_.prepare(compiled_.textures, width, height);

    FrameContext frame(gl_, resources_, scene, gpu_scene_, gpu_environment_, settings, width, height);
    for (std::size_t i = 0; i < active_.size(); ++i) {
        gl_.glBeginQuery(GL_TIME_ELAPSED, timer_queries_[i]);
        frame.setAliases(&compiled_.aliases[active_[i].declaration]);
        active_[i].pass->execute(frame);
        gl_.glEndQuery(GL_TIME_ELAPSED);
    }
    gl_.glBindFramebuffer(GL_FRAMEBUFFER, 0);

    FrameTiming timing;
    for (std::size_t i = 0; i < active_.size(); ++i) {
        GLuint64 nanoseconds = 0;
        gl_.glGetQueryObjectui64v(timer_queries_[i], GL_QUERY_RESULT, &nanoseconds);
        const double ms = static_cast<double>(nanoseconds) * 1e-6;
        timing.passes.push_back({active_[i].name, ms});
        timing.gpu_ms += ms;
    }
    return timing;
}

void Renderer::blitOutput(const std::string& name, unsigned target_framebuffer, int width, int height) {
    const unsigned texture = resources_.texture(name);
    if (!texture) return;
    if (!blit_framebuffer_) gl_.glCreateFramebuffers(1, &blit_framebuffer_);
    gl_.glNamedFramebufferTexture(blit_framebuffer_, GL_COLOR_ATTACHMENT0, texture, 0);
    gl_.glNamedFramebufferReadBuffer(blit_framebuffer_, GL_COLOR_ATTACHMENT0);
    gl_.glBlitNamedFramebuffer(blit_framebuffer_, target_framebuffer, 0, 0, resources_.width(), resources_.height(), 0,
                               0, width, height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
}

Result<FloatImage> Renderer::read(const std::string& name) {
    const unsigned texture = resources_.texture(name);
    if (!texture) return makeError("no texture '" + name + "' in the last frame");
    FloatImage image;
    image.width = resources_.width();
    image.height = resources_.height();
    image.channels = 4;
    std::vector<float> bottom_up(static_cast<std::size_t>(image.width) * image.height * 4);
    gl_.glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(bottom_up.size() * sizeof(float)),
                          bottom_up.data());
    image.pixels.resize(bottom_up.size());
    const std::size_t row = static_cast<std::size_t>(image.width) * 4;
    for (int y = 0; y < image.height; ++y)
        std::copy_n(&bottom_up[static_cast<std::size_t>(image.height - 1 - y) * row], row, &image.pixels[y * row]);
    return image;
}

void Renderer::release() {
    for (auto& active : active_) active.pass->release(gl_);
    active_.clear();
    if (!timer_queries_.empty()) gl_.glDeleteQueries(static_cast<GLsizei>(timer_queries_.size()), timer_queries_.data());
    timer_queries_.clear();
    if (blit_framebuffer_) gl_.glDeleteFramebuffers(1, &blit_framebuffer_);
    blit_framebuffer_ = 0;
    resources_.release();
    if (!initialised_) return;
    gpu_scene_.release();
    gpu_environment_.release();
    initialised_ = false;
}

}  // namespace opal
