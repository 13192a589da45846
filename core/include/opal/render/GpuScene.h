#pragma once
// The teeth as OpenGL buffers: one vertex array per tooth, uploaded when its mesh changes (a
// mesh is immutable once shared, so its address identifies its contents).

#include "opal/layers/InwardChord.h"
#include "opal/render/ToothTransport.h"
#include "opal/scene/Scene.h"
#include "opal/util/Result.h"

#include <glm/vec3.hpp>

#include <array>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

class QOpenGLFunctions_4_5_Core;

namespace opal {

// Per tooth: the enamel, whose vertices also carry their dentine position (the enamel-to-dentine
// map) and their enamel thickness t (eq. 5), and the dentine surface on its own.
//   enamel attributes: 0 position, 1 normal, 2 colour, 3 dentine position, 4 enamel thickness (mm),
//   5 the tooth's chord along the inward normal (mm, layers/InwardChord.h)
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
    // The enamel for the farthest layer, with position and normal (attributes 0 and 1). Every
    // layer but the nearest enamel is seen only through thicknesses and the scattering kernel,
    // so past a budget of triangles (FrameSettings::hidden_layer_triangle_budget) that layer and
    // the dentine's two are drawn from a clustered copy (mesh/VertexClustering.h); below it,
    // far_enamel_vertex_array is vertex_array and the dentine arrays hold the dentine itself.
    unsigned far_enamel_vertex_array = 0;
    int far_enamel_index_count = 0;
    unsigned far_enamel_vertex_buffer = 0;  // 0 where the enamel's own arrays are drawn
    unsigned far_enamel_index_buffer = 0;
    int dentine_source_triangles = 0;       // the dentine's own, caps included, that its arrays stand for
    // The light through the tooth's own shape (render/ToothTransport.h), per enamel vertex (caps
    // included), in half floats: attributes 6, 7, 8 from binding 1, the enamel, dentine and
    // far-side parts (w 1 where walked, 0 where the shading falls back on its tables), 9 the
    // light's slope over the direction it leaves in, 10 the sky cone (ToothTransport::vertexLight).
    unsigned light_buffer = 0;
    int light_vertices = 0;
};

// Past this many triangles (caps included) a surface's hidden layers are drawn from a clustered
// copy of about this many, by default. The bundled scans and most single teeth stay below it.
inline constexpr int kHiddenLayerTriangleBudget = 65536;

// The longest inward chord measured (mm): the ball table's largest diameter.
inline constexpr float kLongestInwardChordMm = 64.f;

class GpuScene {
public:
    ~GpuScene();
    // hidden_layer_triangle_budget: see GpuMesh; 0 draws every layer from the meshes themselves.
    // wait_for_transport: walk the light through teeth that changed before returning (seconds;
    // images written to files), rather than on a worker while the frames fall back on the tables.
    void update(QOpenGLFunctions_4_5_Core& gl, const Scene& scene, int hidden_layer_triangle_budget = kHiddenLayerTriangleBudget,
                bool wait_for_transport = true);
    void release();
    const std::vector<GpuMesh>& meshes() const { return meshes_; }
    // The last update that uploaded anything: all of it, and the clustering within it.
    double uploadMs() const { return upload_ms_; }
    double clusteringMs() const { return clustering_ms_; }
    double chordMs() const { return chord_ms_; }
    // The thinnest wall of the teeth as last uploaded (not the gingiva or a cast base): the
    // shortest inward chord, where it starts and on which tooth (none without teeth).
    struct ThinnestWall {
        double mm = 0.0;
        glm::vec3 position{0.f};
        int tooth = -1;
    };
    std::optional<ThinnestWall> thinnestWall() const;

    // The time the last walk of a tooth's light took (on a worker, or in update when waited for).
    double transportMs() const { return transport_ms_; }
    // Whether a walk of a tooth's light is still being made: the frames fall back on the tables
    // (or the last walk) meanwhile, and another frame should follow.
    bool transportPending() const;
    // The walks' passes done and wanted, over the teeth still walking (0 of 0 when none is).
    std::pair<int, int> transportProgress() const;

private:
    // The walks of each tooth's light (by index) when its surfaces or the material change, and
    // the per-vertex light when they or the environment do.
    void updateTransport(const Scene& scene, bool wait);
    std::vector<ToothTransport> transports_;
    std::vector<std::shared_ptr<const ToothTransport::Surfaces>> transport_surfaces_;  // by index, as uploaded; none: not a tooth
    bool lit_ = false, lit_transport_ = false;
    std::shared_ptr<const EnvironmentImage> lit_image_;
    double lit_rotation_ = 0.0, transport_ms_ = 0.0;
    std::array<glm::dvec3, optics::kHarmonics> lit_harmonics_{};  // the environment's light as last projected
    // The inward chords of each tooth's enamel, by index, kept from one upload to the next
    // (an edit casts again only the rays of the vertices it moved).
    std::vector<layers::InwardChordCache> chord_caches_;
    std::vector<char> is_tooth_;  // by index, as last uploaded: gingiva and bases have no wall
    QOpenGLFunctions_4_5_Core* gl_ = nullptr;
    std::vector<GpuMesh> meshes_;
    int hidden_layer_triangle_budget_ = kHiddenLayerTriangleBudget;
    double upload_ms_ = 0.0, clustering_ms_ = 0.0, chord_ms_ = 0.0;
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
