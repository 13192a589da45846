#pragma once
// The textures of one frame, by name, sized to the frame, and the framebuffers that bind them.

#include "opal/render/RenderGraph.h"

#include <map>
#include <string>
#include <vector>

class QOpenGLFunctions_4_5_Core;

namespace opal {

class FrameResources {
public:
    explicit FrameResources(QOpenGLFunctions_4_5_Core& gl) : gl_(gl) {}
    ~FrameResources() { release(); }

    // (Re)allocates every texture when the size or the set of textures changes.
    void prepare(const std::vector<TextureDesc>& textures, int width, int height);
    unsigned texture(const std::string& name) const;  // 0 when unknown
    unsigned framebuffer(const std::vector<std::string>& colour, const std::string& depth);
    int width() const { return width_; }
    int height() const { return height_; }
    // Core profile draws need a bound vertex array even when the shader makes its vertices.
    unsigned emptyVertexArray();
    void release();

private:
    QOpenGLFunctions_4_5_Core& gl_;
    std::map<std::string, std::pair<TextureDesc, unsigned>> textures_;
    std::map<std::string, unsigned> framebuffers_;
    unsigned empty_vertex_array_ = 0;
    int width_ = 0, height_ = 0;
};

}  // namespace opal
