#pragma once
// Light transport through the tooth's own shape: for points of its surface, where the light
// that leaves them came from, walked by Monte Carlo through the closed enamel and dentine
// surfaces themselves, and kept in the spherical harmonics of bands 0-2 of the direction it
// arrived from (SphericalHarmonics.h).
//
// The layered tables (LayeredTransportTable.h) stand the tooth in, at each pixel, for a slab or
// a ball; no single stand-in holds what a real crown does with light: a crown lit from above
// sends it down its roots, a fissure sees itself rather than the sky, an incisal edge passes the
// light behind it through a wedge that is thin one way and deep the other. The walk here has all
// of it: every order of scattering in both tissues, refraction and total internal reflection at
// the enamel's surface and at the junction, and light that leaves the tooth only to meet it again
// (a hollow lights itself). Paths are walked backwards from the point, which light reciprocity
// allows: a path starts inwards as diffuse light entering there would, and where it leaves the
// tooth into the open, its weight goes to the direction it leaves in, which is where the light
// it stands for arrives from.
//
// For a point of normal n, the radiance it sends towards the eye at cosine cos v is about
//     T(cos v) / T_diffuse * S(cos v) * (1 + s . v) * sum_k coefficient_k L_k
// with L_k the environment's projection (projectEnvironment), T the front face's transmittance
// and T_diffuse its mean over diffuse light (under a uniform world of radiance 1 the sum is the
// share of the light that comes back out, as LayeredSlab's shares are), S the spread over the
// exit angles that a ball's walk measures (LayeredSlab.h, exitSpread), and s the slope of the
// light over the direction v it leaves in, across the surface. That slope is the walk's too:
// enamel scatters forward (g 0.96; its transport mean free path, 2.4 mm in green, is longer than
// it is thick), so the light that leaves towards one side came in, for the most part, from the
// other. Each part keeps, beside the light (row 0), the moments of G = the radiance under the
// front face over the cosine-distributed exit directions w: E[G], E[G x], E[G y] (rows 1-3; x, y
// across the surface in the point's frame, pointFrame), from which s = 4 (E[G x], E[G y]) / E[G]
// (E[x^2] = 1/4 over those directions). (A walk from the refracted view alone, at one camera,
// agreed with the path tracer on the bundled molar lit from one side, 1.51 against 1.51 between
// its lit and its unlit half; without the slope the walk gave 1.43.)

#include "opal/mesh/VertexClustering.h"
#include "opal/optics/SphericalHarmonics.h"
#include "opal/scene/Material.h"

#include <glm/vec3.hpp>

#include <array>
#include <atomic>
#include <cstdint>
#include <optional>
#include <vector>

namespace opal::optics {

// The parts of the light a point sends out, as the shading terms name them: scattered in the
// enamel alone, having been in the dentine, and having entered on the tooth's far side (where
// the surface faces away from the point: the back-lit light).
enum class SurfaceTransportPart { Enamel = 0, Dentine = 1, FarSide = 2 };
inline constexpr int kSurfaceTransportParts = 3;

// What each part keeps per harmonic: the light, then the moments of G (E[G], E[G x], E[G y]).
inline constexpr int kExitRows = 4;

// A point's frame: two directions across the surface, then its unit normal. The walk and whoever
// reads its moments take the same one.
struct PointFrame {
    glm::dvec3 tangent, bitangent, normal;
};
PointFrame pointFrame(const glm::dvec3& unit_normal);

struct SurfaceTransportSettings {
    int paths = 256;        // per point and channel
    std::uint64_t seed = 1;
    // The similarity relation, as the tables walk it (tableWalkSettings).
    double enamel_similarity_g = 0.8;
    double dentine_similarity_g = 0.5;
    // How often light that left the tooth may meet it again before it is taken as the sky's.
    int outside_bounces = 3;
    // Set from another thread to stop the walk early (what it returns is then incomplete).
    const std::atomic<bool>* cancel = nullptr;
};

// The tooth's closed surfaces, wound outwards, each with its vertices' normals: the smooth
// surface the triangles stand for, at which light bends (none: the flat triangles). The dentine
// may be empty.
struct ToothShape {
    IndexedTriangles enamel, dentine;
    std::vector<glm::vec3> enamel_normals, dentine_normals;
};

class SurfaceTransport {
public:
    SurfaceTransport() = default;
    explicit SurfaceTransport(std::size_t points) : coefficients_(points * kStride, 0.f) {}
    std::size_t points() const { return coefficients_.size() / kStride; }
    // One point's part in one channel: kExitRows rows of kHarmonics (the light, then the moments).
    float* at(std::size_t point, SurfaceTransportPart part, int channel) {
        return coefficients_.data() + point * kStride + (std::size_t(part) * 3 + std::size_t(channel)) * kExitRows * kHarmonics;
    }
    const float* at(std::size_t point, SurfaceTransportPart part, int channel) const {
        return coefficients_.data() + point * kStride + (std::size_t(part) * 3 + std::size_t(channel)) * kExitRows * kHarmonics;
    }
    // Adds another walk of the same points (of other paths) to this one, weighted: running means.
    void accumulate(const SurfaceTransport& other, float weight) {
        for (std::size_t i = 0; i < coefficients_.size() && i < other.coefficients_.size(); ++i)
            coefficients_[i] += weight * (other.coefficients_[i] - coefficients_[i]);
    }
    // Every coefficient, as stored (for a cache of walks).
    std::vector<float>& coefficientData() { return coefficients_; }
    const std::vector<float>& coefficientData() const { return coefficients_; }
    // The part's light, sum_k coefficient_k L_k per channel, for an environment's projection.
    glm::vec3 light(std::size_t point, SurfaceTransportPart part, const std::array<glm::dvec3, kHarmonics>& environment) const;
    // The moments of G (E[G], E[G x], E[G y]) per channel, for an environment's projection.
    std::array<glm::vec3, 3> exitMoments(std::size_t point, SurfaceTransportPart part,
                                         const std::array<glm::dvec3, kHarmonics>& environment) const;

private:
    static constexpr std::size_t kStride = std::size_t(kSurfaceTransportParts) * 3 * kExitRows * kHarmonics;
    glm::vec3 row(std::size_t point, SurfaceTransportPart part, int row, const std::array<glm::dvec3, kHarmonics>& environment) const;
    std::vector<float> coefficients_;
};

// The walk from each of the points (on the enamel's surface, with their outward normals) through
// the tooth's shape, with the material's optics per channel. Both cores.
SurfaceTransport walkSurfaceTransport(const ToothShape& shape, const Material& material, const std::vector<glm::vec3>& positions,
                                      const std::vector<glm::vec3>& normals, const SurfaceTransportSettings& settings = {});

// Walks kept once per machine (util/Paths.h, cacheDirectory "surface-transport"), by two
// independent hashes of everything a walk depends on: the shape, the material, the points and
// the settings (all but `cancel`).
struct SurfaceTransportKey {
    std::uint64_t a = 0, b = 0;
};
SurfaceTransportKey surfaceTransportKey(const ToothShape& shape, const Material& material, const std::vector<glm::vec3>& positions,
                                        const std::vector<glm::vec3>& normals, const SurfaceTransportSettings& settings);
// The walk of this key for `points` points, if one was kept.
std::optional<SurfaceTransport> readSurfaceTransport(const SurfaceTransportKey& key, std::size_t points);
void keepSurfaceTransport(const SurfaceTransportKey& key, const SurfaceTransport& transport);

// The walk read from the cache, or walked and kept there (a cancelled walk is not kept).
SurfaceTransport cachedSurfaceTransport(const ToothShape& shape, const Material& material, const std::vector<glm::vec3>& positions,
                                        const std::vector<glm::vec3>& normals, const SurfaceTransportSettings& settings = {});

}  // namespace opal::optics
