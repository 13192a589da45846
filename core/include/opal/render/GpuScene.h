#pragma once
// The teeth as OpenGL buffers: one vertex array per tooth, uploaded when its mesh changes (a
// mesh is immutable once shared, so its address identifies its contents).

#include "opal/scene/Scene.h"
#include "opal/util/Result.h"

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
    // Every surface is uploaded closed, its holes capped with flat fans (a crown shell is cut
    // at its margin), so the layer draws can be one-sided: front faces for the nearest surface,
    // back faces for the farthest. index_count and dentine_index_count include the caps.
    int cap_count = 0;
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

// The environment as OpenGL state, prefiltered on the GPU when a map is loaded:
//  - the radiance map with a box-filtered mip chain (the source of the filtering);
//  - glossy levels: a texture of the same size whose level k (k >= 1) is the map convolved with a
//    normalised Phong lobe of exponent 4^(7 - k) (4096 at level 1, a lobe of about 1 degree, down
//    to 1 at level 7), by filtered importance sampling; level 0 is the map itself (a mirror);
//  - the irradiance map: E(n)/pi on a 64x32 equirectangular grid, integrated over the 64x32 mip
//    of the radiance.
class ShaderLibrary;

class GpuEnvironment {
public:
    ~GpuEnvironment();
    Status update(QOpenGLFunctions_4_5_Core& gl, const Environment& environment, const ShaderLibrary& shaders);
    void release();
    unsigned radianceTexture() const { return prefiltered_; }
    unsigned irradianceTexture() const { return irradiance_; }
    int levels() const { return levels_; }
    bool valid() const { return prefiltered_ != 0; }
    double prefilterMs() const { return prefilter_ms_; }

    static double phongExponentOfLevel(int level);  // 4^(7 - level)

private:
    QOpenGLFunctions_4_5_Core* gl_ = nullptr;
    std::shared_ptr<const EnvironmentImage> source_image_;
    unsigned source_ = 0, prefiltered_ = 0, irradiance_ = 0;
    unsigned prefilter_program_ = 0, irradiance_program_ = 0;
    int levels_ = 1;
    double prefilter_ms_ = 0.0;
};

}  // namespace opal
