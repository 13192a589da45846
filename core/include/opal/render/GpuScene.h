#pragma once
// The teeth as OpenGL buffers: one vertex array per tooth, uploaded when its mesh changes (a
// mesh is immutable once shared, so its address identifies its contents).

#include "opal/scene/Scene.h"

#include <glm/vec3.hpp>

#include <memory>
#include <vector>

class QOpenGLFunctions_4_5_Core;

namespace opal {

struct GpuMesh {
    std::shared_ptr<const ToothMesh> source;
    unsigned vertex_array = 0;
    unsigned vertex_buffer = 0;
    unsigned index_buffer = 0;
    int index_count = 0;
    int tooth_index = 0;
};

class GpuScene {
public:
    ~GpuScene();
    void update(QOpenGLFunctions_4_5_Core& gl, const Scene& scene);
    void release();
    const std::vector<GpuMesh>& meshes() const { return meshes_; }

private:
    QOpenGLFunctions_4_5_Core* gl_ = nullptr;
    std::vector<GpuMesh> meshes_;
};

// The environment as OpenGL state: the equirectangular radiance with a full mip chain (glossy
// lookups pick a level by roughness) and the irradiance coefficients for diffuse lookups.
class GpuEnvironment {
public:
    ~GpuEnvironment();
    void update(QOpenGLFunctions_4_5_Core& gl, const Environment& environment);
    void release();
    unsigned radianceTexture() const { return texture_; }
    int mipLevels() const { return mip_levels_; }
    const IrradianceSH& irradiance() const { return irradiance_; }
    bool valid() const { return texture_ != 0; }

private:
    QOpenGLFunctions_4_5_Core* gl_ = nullptr;
    std::shared_ptr<const EnvironmentImage> source_;
    unsigned texture_ = 0;
    int mip_levels_ = 1;
    IrradianceSH irradiance_;
};

}  // namespace opal
