#pragma once
// Runs a frame: the passes of the render-pass plugins, ordered by the RenderGraph, then the
// display pass, which turns scene-linear "radiance" into display code values ("display") with
// the chosen display transform. Used the same way by the GUI viewport and by opal-render.

#include "opal/io/Image.h"
#include "opal/render/FrameResources.h"
#include "opal/render/GpuScene.h"
#include "opal/render/RenderPass.h"
#include "opal/render/ShaderLibrary.h"

#include <memory>
#include <string>
#include <vector>

class QOpenGLFunctions_4_5_Core;

namespace opal {

class DisplayTransform;

struct PassTiming {
    std::string pass;
    double gpu_ms = 0.0;
};

struct FrameTiming {
    std::vector<PassTiming> passes;
    double gpu_ms = 0.0;  // all passes
};

// The two outputs every pipeline produces.
inline constexpr const char* radiance_output = "radiance";  // RGBA16F scene-linear, alpha = coverage
inline constexpr const char* display_output = "display";    // RGBA8 display-referred

class Renderer {
public:
    Renderer(QOpenGLFunctions_4_5_Core& gl, ShaderLibrary shaders);
    ~Renderer();

    void addPass(std::unique_ptr<RenderPass> pass);
    // The display transform's GLSL becomes the shader include "display_transform.glsl".
    Status setDisplayTransform(const DisplayTransform& transform, const std::string& display, const std::string& view);

    // Orders the passes and compiles every shader. Messages name the pass that failed.
    Status initialise();
    std::string describeGraph() const;

    Result<FrameTiming> render(const Scene& scene, int width, int height, const FrameSettings& settings);
    unsigned outputTexture(const std::string& name) const { return resources_.texture(name); }
    // Copies an output of the last frame into another framebuffer (a window's), scaled to fit.
    void blitOutput(const std::string& name, unsigned target_framebuffer, int width, int height);
    // Reads a texture of the last frame back, top row first.
    Result<FloatImage> read(const std::string& name);

    // How long the last environment map took to prefilter (ms, on the GL clock of this thread).
    double environmentPrefilterMs() const { return gpu_environment_.prefilterMs(); }
    // The last upload of changed meshes, and the part of it spent clustering hidden layers.
    double sceneUploadMs() const { return gpu_scene_.uploadMs(); }
    // The part of it spent measuring the inward chords (layers/InwardChord.h).
    double inwardChordMs() const { return gpu_scene_.chordMs(); }
    double surfaceTransportMs() const { return gpu_scene_.transportMs(); }
    // The thinnest wall of the teeth rendered last (LayerView::WallThickness).
    std::optional<GpuScene::ThinnestWall> thinnestWall() const { return gpu_scene_.thinnestWall(); }
    // Whether the light through a tooth's shape is still being walked (another frame will show it).
    bool transportPending() const { return gpu_scene_.transportPending(); }
    std::pair<int, int> transportProgress() const { return gpu_scene_.transportProgress(); }
    double hiddenLayerClusteringMs() const { return gpu_scene_.clusteringMs(); }

    void release();

private:
    QOpenGLFunctions_4_5_Core& gl_;
    ShaderLibrary shaders_;
    struct ActivePass {
        RenderPass* pass;
        std::string name;
        std::size_t declaration;  // index into compiled_.aliases
    };
    std::vector<std::unique_ptr<RenderPass>> passes_;  // as added; the display pass last
    std::vector<ActivePass> active_;                   // in graph order, culled ones left out
    CompiledGraph compiled_;
    std::string graph_description_;
    FrameResources resources_;
    GpuScene gpu_scene_;
    GpuEnvironment gpu_environment_;
    std::vector<unsigned> timer_queries_;
    unsigned blit_framebuffer_ = 0;
    bool initialised_ = false;
};

}  // namespace opal
