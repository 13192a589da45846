#pragma once
// The teeth as OpenGL buffers: one vertex array per tooth, uploaded when its mesh changes (a
// mesh is immutable once shared, so its address identifies its contents).

#include "opal/scene/Scene.h"

#include <glm/vec3.hpp>

#include <memory>
#include <vector>

class QOpenGLFunctions_4_5_Core;

namespace opal {

// Per tooth: the enamel, whose vertices also carry their dentine position (the enamel-to-dentine
// map) and their enamel thickness t (eq. 5), and the dentine surface on its own.
//   enamel attributes: 0 position, 1 normal, 2 colour, 3 dentine position, 4 enamel thickness (mm)
//   dentine attributes: 0 position, 1 normal
struct GpuMesh {
    std::shared_ptr<const ToothMesh> source;
    std::shared_ptr<const ToothMesh> dentine_source;
    EnamelThickness thickness;
    unsigned vertex_array = 0;
    unsigned vertex_buffer = 0;
    unsigned index_buffer = 0;
    int index_count = 0;
    unsigned dentine_vertex_array = 0;
    unsigned dentine_vertex_buffer = 0;
    unsigned dentine_index_buffer = 0;
    int dentine_index_count = 0;  // 0: no dentine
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
