#include "opal/render/FrameResources.h"

#include <QOpenGLFunctions_4_5_Core>

namespace opal {

namespace {
GLenum internalFormat(TextureFormat format) {
    switch (format) {
        case TextureFormat::RGBA8: return GL_RGBA8;
        case TextureFormat::RGBA16F: return GL_RGBA16F;
        case TextureFormat::RGBA32F: return GL_RGBA32F;
        case TextureFormat::R32F: return GL_R32F;
        case TextureFormat::RG32F: return GL_RG32F;
        case TextureFormat::Depth32F: return GL_DEPTH_COMPONENT32F;
    }
    return GL_RGBA16F;
}
}  // namespace

void FrameResources::release() {
    for (auto& [name, framebuffer] : framebuffers_) gl_.glDeleteFramebuffers(1, &framebuffer);
    for (auto& [name, entry] : textures_) gl_.glDeleteTextures(1, &entry.second);
    if (empty_vertex_array_) gl_.glDeleteVertexArrays(1, &empty_vertex_array_);
    empty_vertex_array_ = 0;
    framebuffers_.clear();
    textures_.clear();
    width_ = height_ = 0;
}

void FrameResources::prepare(const std::vector<TextureDesc>& textures, int width, int height) {
    bool same = width == width_ && height == height_ && textures.size() == textures_.size();
    for (std::size_t i = 0; same && i < textures.size(); ++i) {
        const auto it = textures_.find(textures[i].name);
        same = it != textures_.end() && it->second.first.format == textures[i].format;
    }
    if (same) return;
    release();
    width_ = width;
    height_ = height;
    for (const TextureDesc& desc : textures) {
        unsigned texture = 0;
        gl_.glCreateTextures(GL_TEXTURE_2D, 1, &texture);
        gl_.glTextureStorage2D(texture, 1, internalFormat(desc.format), width, height);
        // Passes read neighbouring texels explicitly; nearest keeps G-buffer values unblended.
        gl_.glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl_.glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        gl_.glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl_.glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        textures_[desc.name] = {desc, texture};
    }
}

unsigned FrameResources::emptyVertexArray() {
    if (!empty_vertex_array_) gl_.glCreateVertexArrays(1, &empty_vertex_array_);
    return empty_vertex_array_;
}

unsigned FrameResources::texture(const std::string& name) const {
    const auto it = textures_.find(name);
    return it == textures_.end() ? 0 : it->second.second;
}

unsigned FrameResources::framebuffer(const std::vector<std::string>& colour, const std::string& depth) {
    std::string key = depth + "|";
    for (const auto& name : colour) key += name + ",";
    if (const auto it = framebuffers_.find(key); it != framebuffers_.end()) return it->second;
    unsigned framebuffer = 0;
    gl_.glCreateFramebuffers(1, &framebuffer);
    std::vector<GLenum> buffers;
    for (std::size_t i = 0; i < colour.size(); ++i) {
        gl_.glNamedFramebufferTexture(framebuffer, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i), texture(colour[i]), 0);
        buffers.push_back(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i));
    }
    if (!depth.empty()) gl_.glNamedFramebufferTexture(framebuffer, GL_DEPTH_ATTACHMENT, texture(depth), 0);
    gl_.glNamedFramebufferDrawBuffers(framebuffer, static_cast<GLsizei>(buffers.size()), buffers.data());
    framebuffers_[key] = framebuffer;
    return framebuffer;
}

}  // namespace opal
