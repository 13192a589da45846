#include "opal/render/GpuScene.h"

#include <QOpenGLFunctions_4_5_Core>

#include <algorithm>
#include <cmath>

namespace opal {

namespace {
struct Vertex {
    float position[3];
    float normal[3];
    std::uint8_t colour[4];
};
static_assert(sizeof(Vertex) == 28);
}  // namespace

GpuScene::~GpuScene() { release(); }

void GpuScene::release() {
    if (!gl_) return;
    for (GpuMesh& mesh : meshes_) {
        gl_->glDeleteVertexArrays(1, &mesh.vertex_array);
        gl_->glDeleteBuffers(1, &mesh.vertex_buffer);
        gl_->glDeleteBuffers(1, &mesh.index_buffer);
    }
    meshes_.clear();
}

void GpuScene::update(QOpenGLFunctions_4_5_Core& gl, const Scene& scene) {
    gl_ = &gl;
    bool unchanged = meshes_.size() == scene.teeth.size();
    for (std::size_t i = 0; unchanged && i < meshes_.size(); ++i)
        unchanged = meshes_[i].source == scene.teeth[i].enamelShared();
    if (unchanged) return;
    release();
    gl_ = &gl;
    for (std::size_t t = 0; t < scene.teeth.size(); ++t) {
        const ToothMesh& mesh = scene.teeth[t].enamel();
        std::vector<Vertex> vertices(mesh.n_vertices());
        for (const auto v : mesh.vertices()) {
            const auto& p = mesh.point(v);
            const auto& n = mesh.normal(v);
            const auto& c = mesh.color(v);
            vertices[v.idx()] = {{p[0], p[1], p[2]}, {n[0], n[1], n[2]}, {c[0], c[1], c[2], c[3]}};
        }
        std::vector<std::uint32_t> indices;
        indices.reserve(mesh.n_faces() * 3);
        for (const auto f : mesh.faces())
            for (const auto v : mesh.fv_range(f)) indices.push_back(static_cast<std::uint32_t>(v.idx()));

        GpuMesh gpu;
        gpu.source = scene.teeth[t].enamelShared();
        gpu.tooth_index = static_cast<int>(t);
        gpu.index_count = static_cast<int>(indices.size());
        gl.glCreateVertexArrays(1, &gpu.vertex_array);
        gl.glCreateBuffers(1, &gpu.vertex_buffer);
        gl.glCreateBuffers(1, &gpu.index_buffer);
        gl.glNamedBufferStorage(gpu.vertex_buffer, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
                                vertices.data(), 0);
        gl.glNamedBufferStorage(gpu.index_buffer, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
                                indices.data(), 0);
        gl.glVertexArrayVertexBuffer(gpu.vertex_array, 0, gpu.vertex_buffer, 0, sizeof(Vertex));
        gl.glVertexArrayElementBuffer(gpu.vertex_array, gpu.index_buffer);
        gl.glEnableVertexArrayAttrib(gpu.vertex_array, 0);
        gl.glVertexArrayAttribFormat(gpu.vertex_array, 0, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, position));
        gl.glVertexArrayAttribBinding(gpu.vertex_array, 0, 0);
        gl.glEnableVertexArrayAttrib(gpu.vertex_array, 1);
        gl.glVertexArrayAttribFormat(gpu.vertex_array, 1, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, normal));
        gl.glVertexArrayAttribBinding(gpu.vertex_array, 1, 0);
        gl.glEnableVertexArrayAttrib(gpu.vertex_array, 2);
        gl.glVertexArrayAttribFormat(gpu.vertex_array, 2, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(Vertex, colour));
        gl.glVertexArrayAttribBinding(gpu.vertex_array, 2, 0);
        meshes_.push_back(gpu);
    }
}

GpuEnvironment::~GpuEnvironment() { release(); }

void GpuEnvironment::release() {
    if (gl_ && texture_) gl_->glDeleteTextures(1, &texture_);
    texture_ = 0;
    source_.reset();
}

void GpuEnvironment::update(QOpenGLFunctions_4_5_Core& gl, const Environment& environment) {
    if (environment.image == source_ && texture_) return;
    release();
    gl_ = &gl;
    source_ = environment.image;
    irradiance_ = environment.irradiance;
    if (!source_ || source_->width <= 0) return;
    const EnvironmentImage& image = *source_;
    mip_levels_ = 1 + static_cast<int>(std::floor(std::log2(std::max(image.width, image.height))));
    gl.glCreateTextures(GL_TEXTURE_2D, 1, &texture_);
    gl.glTextureStorage2D(texture_, mip_levels_, GL_RGB16F, image.width, image.height);
    gl.glTextureSubImage2D(texture_, 0, 0, 0, image.width, image.height, GL_RGB, GL_FLOAT, image.rgb.data());
    gl.glGenerateTextureMipmap(texture_);
    gl.glTextureParameteri(texture_, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl.glTextureParameteri(texture_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.glTextureParameteri(texture_, GL_TEXTURE_WRAP_S, GL_REPEAT);
    gl.glTextureParameteri(texture_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

}  // namespace opal
