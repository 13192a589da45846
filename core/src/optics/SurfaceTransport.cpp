#include "opal/optics/SurfaceTransport.h"

#include "opal/mesh/TriangleBvh.h"
#include "opal/optics/Fresnel.h"
#include "opal/optics/LayeredSlab.h"
#include "opal/util/ParallelFor.h"
#include "WalkSteps.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

namespace opal::optics {

PointFrame pointFrame(const glm::dvec3& n) {
    const glm::dvec3 helper = std::abs(n.y) < 0.9 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(1.0, 0.0, 0.0);
    const glm::dvec3 tangent = glm::normalize(glm::cross(n, helper));
    return {tangent, glm::cross(n, tangent), n};
}

glm::vec3 SurfaceTransport::row(std::size_t point, SurfaceTransportPart part, int row,
                                const std::array<glm::dvec3, kHarmonics>& environment) const {
    glm::dvec3 sum(0.0);
    for (int c = 0; c < 3; ++c) {
        const float* t = at(point, part, c) + row * kHarmonics;
        for (int k = 0; k < kHarmonics; ++k) sum[c] += double(t[k]) * environment[std::size_t(k)][c];
    }
    return glm::vec3(sum);
}

glm::vec3 SurfaceTransport::light(std::size_t point, SurfaceTransportPart part, const std::array<glm::dvec3, kHarmonics>& environment) const {
    return row(point, part, 0, environment);
}

std::array<glm::vec3, 3> SurfaceTransport::exitMoments(std::size_t point, SurfaceTransportPart part,
                                                       const std::array<glm::dvec3, kHarmonics>& environment) const {
    return {row(point, part, 1, environment), row(point, part, 2, environment), row(point, part, 3, environment)};
}

namespace {

using namespace walk_steps;

// How far a point is from the nearest surface at least: the distance from the centre of its cell
// of a grid over the tooth, less how far the point is from that centre (the triangle
// inequality). A step shorter than that meets no surface, and needs no ray: most steps in the
// dentine's interior, whose free path is a quarter of a millimetre.
class Clearance {
public:
    Clearance() = default;
    explicit Clearance(const TriangleBvh& bvh) {
        if (bvh.size() == 0) return;
        glm::dvec3 low(std::numeric_limits<double>::infinity()), high(-std::numeric_limits<double>::infinity());
        for (std::size_t t = 0; t < bvh.size(); ++t)
            for (const glm::dvec3& corner : bvh.triangle(int(t))) low = glm::min(low, corner), high = glm::max(high, corner);
        const glm::dvec3 extent = high - low;
        cell_ = std::max({extent.x, extent.y, extent.z}) / 40.0;
        if (!(cell_ > 0.0)) return;
        origin_ = low - cell_;
        for (int a = 0; a < 3; ++a) size_[a] = int(std::ceil(extent[a] / cell_)) + 2;
        distance_.resize(std::size_t(size_[0]) * std::size_t(size_[1]) * std::size_t(size_[2]));
        parallelFor(distance_.size(), [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) {
                const TriangleBvh::Closest c = bvh.closest(centre(i));
                distance_[i] = float(std::sqrt(c.squared_distance));
            }
        }, 64);
    }
    double at(const glm::dvec3& p) const {
        if (distance_.empty()) return 0.0;
        int cell[3];
        for (int a = 0; a < 3; ++a) {
            cell[a] = int(std::floor((p[a] - origin_[a]) / cell_));
            if (cell[a] < 0 || cell[a] >= size_[a]) return 0.0;
        }
        const std::size_t i = (std::size_t(cell[2]) * std::size_t(size_[1]) + std::size_t(cell[1])) * std::size_t(size_[0]) + std::size_t(cell[0]);
        // A float distance, short of the double by its rounding at most.
        return double(distance_[i]) * (1.0 - 1e-6) - glm::length(p - centre(i));
    }

private:
    glm::dvec3 centre(std::size_t i) const {
        const std::size_t x = i % std::size_t(size_[0]), y = (i / std::size_t(size_[0])) % std::size_t(size_[1]),
                          z = i / (std::size_t(size_[0]) * std::size_t(size_[1]));
        return origin_ + (glm::dvec3(double(x), double(y), double(z)) + 0.5) * cell_;
    }
    glm::dvec3 origin_{0.0};
    double cell_ = 0.0;
    int size_[3] = {0, 0, 0};
    std::vector<float> distance_;
};

// Both surfaces in one hierarchy, the enamel's triangles first, with their outward unit normals.
struct ToothSurfaces {
    TriangleBvh bvh;
    std::vector<glm::dvec3> normals;                      // per triangle, of its plane
    std::vector<std::array<glm::dvec3, 3>> corner_normals;  // per triangle, its corners' (none: flat)
    std::size_t enamel_triangles = 0;
    Clearance clearance;
};

std::vector<TriangleBvh::Triangle> trianglesOf(const IndexedTriangles& enamel, const IndexedTriangles& dentine) {
    std::vector<TriangleBvh::Triangle> triangles;
    triangles.reserve(enamel.triangleCount() + dentine.triangleCount());
    for (const IndexedTriangles* surface : {&enamel, &dentine})
        for (std::size_t t = 0; t < surface->triangleCount(); ++t)
            triangles.push_back({glm::dvec3(surface->positions[surface->indices[3 * t]]),
                                 glm::dvec3(surface->positions[surface->indices[3 * t + 1]]),
                                 glm::dvec3(surface->positions[surface->indices[3 * t + 2]])});
    return triangles;
}

std::vector<glm::dvec3> normalsOf(const std::vector<TriangleBvh::Triangle>& triangles) {
    std::vector<glm::dvec3> normals(triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const glm::dvec3 n = glm::cross(triangles[t][1] - triangles[t][0], triangles[t][2] - triangles[t][0]);
        const double length = glm::length(n);
        normals[t] = length > 0.0 ? n / length : glm::dvec3(0.0);
    }
    return normals;
}

// Russian roulette as soon as a path carries a twentieth of the light: a path in the enamel,
// which absorbs little and reflects much of what meets its surface back in, would otherwise
// take hundreds of steps for its last percent. Unbiased.
bool survivesWalk(double& weight, PathRandom& random) {
    constexpr double kThreshold = 0.15;
    if (weight >= kThreshold) return true;
    if (random.uniform() * kThreshold >= weight) return false;
    weight = kThreshold;
    return true;
}

// How far off a surface a path is set down after it meets the surface, to the side it goes on
// in (mm): far below a tooth's features, far above the rounding of its coordinates.
constexpr double kOffset = 1e-4;

// A path's state: inside the tooth (in the enamel or the dentine), or outside, having left it
// in a direction that may meet it again.
struct Branch {
    glm::dvec3 position, direction;
    double weight = 0.0;
    bool outside = false, in_dentine = false, visited_dentine = false;
    int bounces = 0;              // times it has left the tooth and met it again
    glm::dvec3 exit_normal{0.0};  // outside: the normal where it left
};

class PointWalker {
public:
    PointWalker(const ToothSurfaces& surfaces, const SlabChannel& optics, const SurfaceTransportSettings& settings)
        : surfaces_(surfaces), optics_(optics), settings_(settings),
          enamel_(medium(optics.enamel_sigma_a, optics.enamel_sigma_s, optics.enamel_g, optics.enamel_eta, settings.enamel_similarity_g)),
          dentine_(medium(optics.dentine_sigma_a, optics.dentine_sigma_s, optics.dentine_g, optics.dentine_eta,
                          settings.dentine_similarity_g)) {}

    // Adds every path's weight, by part, row and harmonic, into tally[part][row][k] (not yet
    // divided by the paths): the weight times T(cos w), 1, x, y of the path's exit direction w.
    void walkFrom(const glm::dvec3& position, const glm::dvec3& normal, std::uint64_t first_path,
                  double tally[kSurfaceTransportParts][kExitRows][kHarmonics]) {
        const PointFrame frame = pointFrame(normal);
        double start_x = 0.0, start_y = 0.0;  // summed over the paths
        for (int path = 0; path < settings_.paths; ++path) {
            PathRandom random(settings_.seed, first_path + static_cast<std::uint64_t>(path));
            double crossing = 0.0;
            const glm::dvec3 local = enteringDirection(optics_, random, crossing);
            // The outside direction the light this path stands for leaves in is the refraction of
            // the path's start, reversed: across the surface the other way, and eta times as far.
            const double eta = optics_.enamel_eta;
            rows_ = {crossing, 1.0, -eta * local.x, -eta * local.y};
            start_x += rows_[2], start_y += rows_[3];
            Branch start;
            start.position = position - kOffset * normal;
            start.direction = glm::normalize(local.x * frame.tangent + local.y * frame.bitangent - local.z * normal);
            // G, the radiance under the front face; row 0 takes T G.
            start.weight = 1.0;
            pending_.assign(1, start);
            while (!pending_.empty()) {
                Branch branch = pending_.back();
                pending_.pop_back();
                if (branch.outside) followOutside(branch, normal, random, tally);
                else followInside(branch, random);
            }
        }
        // E[G x] = E[(G - E[G]) x], since E[x] = 0 over the starts: the paths' own mean of x,
        // times their G, taken off. Where G hardly changes from path to path (a uniform world,
        // light that has scattered long) the moment is then near nothing, as it should be,
        // rather than the noise of the starts (a few percent of the light, turned with the view).
        for (int part = 0; part < kSurfaceTransportParts; ++part)
            for (int k = 0; k < kHarmonics; ++k) {
                tally[part][2][k] -= tally[part][1][k] * start_x / settings_.paths;
                tally[part][3][k] -= tally[part][1][k] * start_y / settings_.paths;
            }
    }

private:
    // The surface's normal interpolated from its corners' at `at` (the smooth surface the
    // triangles stand for, as the path tracer bends light at it), turned to the face's side.
    glm::dvec3 smoothNormal(int triangle, const glm::dvec3& at) const {
        const glm::dvec3& face = surfaces_.normals[std::size_t(triangle)];
        if (surfaces_.corner_normals.empty()) return face;
        const TriangleBvh::Triangle& corners = surfaces_.bvh.triangle(triangle);
        const glm::dvec3 e1 = corners[1] - corners[0], e2 = corners[2] - corners[0], r = at - corners[0];
        const double d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
        const double r1 = glm::dot(r, e1), r2 = glm::dot(r, e2), det = d11 * d22 - d12 * d12;
        if (det <= 0.0) return face;
        const double v = std::clamp((d22 * r1 - d12 * r2) / det, 0.0, 1.0), w = std::clamp((d11 * r2 - d12 * r1) / det, 0.0, 1.0);
        const auto& c = surfaces_.corner_normals[std::size_t(triangle)];
        const glm::dvec3 n = (1.0 - v - w) * c[0] + v * c[1] + w * c[2];
        const double length = glm::length(n);
        if (length <= 0.0 || glm::dot(n, face) <= 0.0) return face;
        return n / length;
    }
    // A direction bent at the smooth normal that would land on the wrong side of the face
    // (through it where it should be reflected, or back where it should go through) is taken
    // from the face's own normal instead.
    glm::dvec3 keepSide(const glm::dvec3& bent, const glm::dvec3& before, const glm::dvec3& face, bool through) const {
        const bool same_side = (glm::dot(bent, face) > 0.0) == (glm::dot(before, face) > 0.0);
        if (same_side == through) return bent;
        return through ? before : glm::normalize(glm::reflect(before, face));
    }

    // Inside: free paths, scattering and the junction, until the path ends or its weight has
    // all left through the surface (each crossing splits off the share that gets out).
    void followInside(Branch b, PathRandom& random) {
        for (int events = 0; events < 100000 && b.weight > 0.0; ++events) {
            const Medium& here = b.in_dentine ? dentine_ : enamel_;
            const double free_path = freePath(here, random);
            const std::optional<TriangleBvh::Hit> hit = free_path < surfaces_.clearance.at(b.position)
                                                            ? std::nullopt
                                                            : surfaces_.bvh.firstHitTriangle(b.position, b.direction, free_path);
            if (!hit) {
                b.position += free_path * b.direction;
                b.weight *= here.albedo;
                b.direction = scatter(here, b.direction, random);
                if (!survivesWalk(b.weight, random)) return;
                continue;
            }
            const glm::dvec3 at = b.position + hit->distance * b.direction;
            const glm::dvec3& face = surfaces_.normals[std::size_t(hit->triangle)];
            const bool enamel_face = std::size_t(hit->triangle) < surfaces_.enamel_triangles;
            // A face met from the side the path should not be on (a fold of the surface, or a
            // degenerate triangle): pass through it. Which side is the face's; how light bends
            // there, the smooth surface's.
            const double face_cosine = glm::dot(b.direction, face);
            const bool crossing = enamel_face ? face_cosine > 0.0 : (b.in_dentine ? face_cosine > 0.0 : face_cosine < 0.0);
            if (!crossing || face == glm::dvec3(0.0)) {
                b.position = at + kOffset * b.direction;
                continue;
            }
            const glm::dvec3 n = smoothNormal(hit->triangle, at);
            const double cosine = glm::dot(b.direction, n);
            if (enamel_face) {
                // Out of the tooth: the share that crosses leaves, the rest is reflected.
                if (const std::optional<double> cos_outside = outsideCosine(optics_, cosine)) {
                    const double escaping = b.weight * frontFaceTransmittance(optics_, *cos_outside);
                    if (const std::optional<glm::dvec3> out = refract(b.direction, -n, optics_.enamel_eta, 1.0); out && escaping > 0.0) {
                        Branch left = b;
                        left.outside = true;
                        left.position = at + kOffset * face;
                        left.direction = keepSide(glm::normalize(*out), b.direction, face, true);
                        left.weight = escaping;
                        left.exit_normal = n;
                        pending_.push_back(left);
                        b.weight -= escaping;
                    }
                }
                b.direction = keepSide(glm::normalize(glm::reflect(b.direction, n)), b.direction, face, false);
                b.position = at - kOffset * face;
                continue;
            }
            // The junction: reflect or refract at random.
            const Medium& next = b.in_dentine ? enamel_ : dentine_;
            const glm::dvec3 facing = cosine < 0.0 ? n : -n;  // against the travel
            const glm::dvec3 face_facing = face_cosine < 0.0 ? face : -face;
            if (random.uniform() < fresnelReflectance(std::abs(cosine), here.eta, next.eta)) {
                b.direction = keepSide(glm::normalize(glm::reflect(b.direction, n)), b.direction, face, false);
                b.position = at + kOffset * face_facing;
                continue;
            }
            if (const std::optional<glm::dvec3> refracted = refract(b.direction, facing, here.eta, next.eta))
                b.direction = keepSide(glm::normalize(*refracted), b.direction, face, true);
            b.position = at - kOffset * face_facing;
            b.in_dentine = !b.in_dentine;
            b.visited_dentine = true;
        }
    }

    // Outside: into the open (the light it stands for arrives from there), or onto the tooth
    // again, where part of it enters and the rest is reflected.
    void followOutside(const Branch& b, const glm::dvec3& point_normal, PathRandom& random,
                       double tally[kSurfaceTransportParts][kExitRows][kHarmonics]) {
        const std::optional<TriangleBvh::Hit> hit =
            b.bounces < settings_.outside_bounces ? surfaces_.bvh.firstHitTriangle(b.position, b.direction) : std::nullopt;
        const glm::dvec3* n = hit ? &surfaces_.normals[std::size_t(hit->triangle)] : nullptr;
        if (!hit || std::size_t(hit->triangle) >= surfaces_.enamel_triangles || glm::dot(b.direction, *n) >= 0.0) {
            const SurfaceTransportPart part = glm::dot(b.exit_normal, point_normal) < 0.0 ? SurfaceTransportPart::FarSide
                                              : b.visited_dentine                        ? SurfaceTransportPart::Dentine
                                                                                         : SurfaceTransportPart::Enamel;
            const std::array<double, kHarmonics> y = sphericalHarmonics(b.direction);
            for (int j = 0; j < kExitRows; ++j)
                for (int k = 0; k < kHarmonics; ++k) tally[int(part)][j][k] += b.weight * rows_[std::size_t(j)] * y[std::size_t(k)];
            return;
        }
        const glm::dvec3 at = b.position + hit->distance * b.direction;
        const glm::dvec3& face = *n;
        const glm::dvec3 smooth = smoothNormal(hit->triangle, at);
        const double cos_outside = std::max(0.0, -glm::dot(b.direction, smooth));
        const double entering = frontFaceTransmittance(optics_, cos_outside);
        Branch reflected = b;
        reflected.position = at + kOffset * face;
        reflected.direction = keepSide(glm::normalize(glm::reflect(b.direction, smooth)), b.direction, face, false);
        reflected.weight = b.weight * (1.0 - entering);
        reflected.bounces = b.bounces + 1;
        if (survivesWalk(reflected.weight, random)) pending_.push_back(reflected);
        if (const std::optional<glm::dvec3> in = refract(b.direction, smooth, 1.0, optics_.enamel_eta)) {
            Branch inside = b;
            inside.outside = false;
            inside.in_dentine = false;
            inside.position = at - kOffset * face;
            inside.direction = keepSide(glm::normalize(*in), b.direction, face, true);
            inside.weight = b.weight * entering;
            inside.bounces = b.bounces + 1;
            if (survivesWalk(inside.weight, random)) pending_.push_back(inside);
        }
    }

    const ToothSurfaces& surfaces_;
    const SlabChannel& optics_;
    const SurfaceTransportSettings& settings_;
    Medium enamel_, dentine_;
    std::vector<Branch> pending_;
    std::array<double, kExitRows> rows_{};  // of the path being walked: T, 1, x, y of its exit direction
};

}  // namespace

SurfaceTransport walkSurfaceTransport(const ToothShape& shape, const Material& material, const std::vector<glm::vec3>& positions,
                                      const std::vector<glm::vec3>& normals, const SurfaceTransportSettings& settings) {
    std::vector<TriangleBvh::Triangle> triangles = trianglesOf(shape.enamel, shape.dentine);
    std::vector<glm::dvec3> triangle_normals = normalsOf(triangles);
    // The corners' normals, where both surfaces have them.
    std::vector<std::array<glm::dvec3, 3>> corner_normals;
    if (shape.enamel_normals.size() == shape.enamel.positions.size() &&
        (shape.dentine.indices.empty() || shape.dentine_normals.size() == shape.dentine.positions.size())) {
        corner_normals.reserve(triangles.size());
        for (const auto& [surface, vertex_normals] : {std::pair{&shape.enamel, &shape.enamel_normals}, std::pair{&shape.dentine, &shape.dentine_normals}})
            for (std::size_t t = 0; t < surface->triangleCount(); ++t)
                corner_normals.push_back({glm::dvec3((*vertex_normals)[surface->indices[3 * t]]), glm::dvec3((*vertex_normals)[surface->indices[3 * t + 1]]),
                                          glm::dvec3((*vertex_normals)[surface->indices[3 * t + 2]])});
    }
    ToothSurfaces surfaces{TriangleBvh(std::move(triangles)), std::move(triangle_normals), std::move(corner_normals),
                           shape.enamel.triangleCount(), {}};
    surfaces.clearance = Clearance(surfaces.bvh);
    const std::array<SlabChannel, 3> optics = {slabChannel(material, 0), slabChannel(material, 1), slabChannel(material, 2)};
    SurfaceTransport transport(positions.size());
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        std::array<PointWalker, 3> walkers = {PointWalker(surfaces, optics[0], settings), PointWalker(surfaces, optics[1], settings),
                                              PointWalker(surfaces, optics[2], settings)};
        for (std::size_t point; (point = next.fetch_add(1)) < positions.size();) {
            if (settings.cancel && settings.cancel->load(std::memory_order_relaxed)) return;
            const glm::dvec3 n = glm::length(normals[point]) > 0.f ? glm::normalize(glm::dvec3(normals[point])) : glm::dvec3(0.0, 0.0, 1.0);
            for (int c = 0; c < 3; ++c) {
                double tally[kSurfaceTransportParts][kExitRows][kHarmonics] = {};
                // Each point its own paths (the same for its three channels): the same paths from
                // every point would make their error one error, the whole tooth a few percent off
                // together; errors of their own average out over the samples a pixel reads.
                walkers[std::size_t(c)].walkFrom(glm::dvec3(positions[point]), n, std::uint64_t(point) * std::uint64_t(settings.paths), tally);
                for (int part = 0; part < kSurfaceTransportParts; ++part) {
                    float* out = transport.at(point, SurfaceTransportPart(part), c);
                    for (int j = 0; j < kExitRows; ++j)
                        for (int k = 0; k < kHarmonics; ++k) out[j * kHarmonics + k] = float(tally[part][j][k] / settings.paths);
                }
            }
        }
    };
    const unsigned cores = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
    std::vector<std::thread> threads;
    for (unsigned i = 1; i < cores; ++i) threads.emplace_back(work);
    work();
    for (std::thread& thread : threads) thread.join();
    return transport;
}

}  // namespace opal::optics
