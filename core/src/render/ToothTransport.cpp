#include "opal/render/ToothTransport.h"

#include "opal/layers/InwardChord.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <string>
#include <mutex>
#include <cstdlib>
#include <thread>

namespace opal {

struct ToothTransport::Job {
    std::atomic<bool> cancel{false}, done{false};
    std::mutex guard;
    std::shared_ptr<const Walk> newest;  // under guard
    bool fresh = false;                  // newest not yet taken
};

TransportQuality TransportQuality::fromEnvironment() {
    TransportQuality quality;
    const char* chosen = std::getenv("OPAL_SURFACE_TRANSPORT");
    const std::string text = chosen ? chosen : "";
    if (text == "off") quality.on = false;
    if (text == "draft") quality.samples = 500, quality.passes = 1, quality.paths_per_pass = 16;
    return quality;
}

namespace {
// Walks the tooth pass by pass (each of its own paths), handing each pass's running mean to
// `publish`; read whole from the disk where it was walked before.
template <class Publish>
void walkTooth(const ToothTransport::Surfaces& surfaces, const Material& material, const std::atomic<bool>* cancel, Publish&& publish) {
    const auto start = std::chrono::steady_clock::now();
    auto walk = std::make_shared<ToothTransport::Walk>();
    const std::vector<glm::vec3>& positions = surfaces.shape.enamel.positions;
    const std::vector<glm::vec3>& normals = surfaces.shape.enamel_normals;

    const TransportQuality quality = TransportQuality::fromEnvironment();
    walk->samples = layers::chooseTransportSamples(positions, normals, surfaces.enamel_area_mm2, quality.samples);
    std::vector<glm::vec3> at, facing;
    for (std::uint32_t v : walk->samples.vertices) at.push_back(positions[v]), facing.push_back(normals[v]);
    walk->normals = facing;
    // What each sample sees of the sky: a few milliseconds, so never kept.
    walk->sky = layers::skyCones(*layers::chordSurface(surfaces.shape.enamel), at, facing);
    optics::SurfaceTransportSettings settings;
    settings.paths = quality.paths_per_pass;
    settings.cancel = cancel;
    // The key of the whole walk: the passes' settings, with the first pass's seed.
    optics::SurfaceTransportSettings whole = settings;
    whole.paths = quality.paths_per_pass * quality.passes;
    const optics::SurfaceTransportKey key = optics::surfaceTransportKey(surfaces.shape, material, at, facing, whole);
    auto elapsed = [&] { return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count(); };
    if (std::optional<optics::SurfaceTransport> kept = optics::readSurfaceTransport(key, at.size())) {
        walk->transport = std::move(*kept);
        walk->passes = quality.passes;
        walk->paths = whole.paths;
        walk->ms = elapsed();
        publish(std::shared_ptr<const ToothTransport::Walk>(std::move(walk)));
        return;
    }
    walk->transport = optics::SurfaceTransport(at.size());
    for (int pass = 0; pass < quality.passes; ++pass) {
        settings.seed = whole.seed + std::uint64_t(pass);
        const optics::SurfaceTransport more = optics::walkSurfaceTransport(surfaces.shape, material, at, facing, settings);
        if (cancel && cancel->load()) return;
        auto next = std::make_shared<ToothTransport::Walk>(*walk);
        next->transport.accumulate(more, 1.f / float(pass + 1));
        next->passes = pass + 1;
        next->paths = (pass + 1) * quality.paths_per_pass;
        next->ms = elapsed();
        walk = next;
        publish(std::shared_ptr<const ToothTransport::Walk>(walk));
    }
    optics::keepSurfaceTransport(key, walk->transport);
}
}  // namespace

ToothTransport::~ToothTransport() {
    for (Worker& worker : workers_) {
        worker.job->cancel = true;
        if (worker.thread.joinable()) worker.thread.join();
    }
}

void ToothTransport::joinFinishedWorkers() {
    std::erase_if(workers_, [](Worker& worker) {
        if (!worker.job->done.load(std::memory_order_acquire)) return false;
        if (worker.thread.joinable()) worker.thread.join();
        return true;
    });
}

void ToothTransport::request(std::shared_ptr<const ToothMesh> enamel, std::shared_ptr<const ToothMesh> dentine, const Material& material,
                             std::shared_ptr<const Surfaces> surfaces, bool wait) {
    if (job_) job_->cancel = true;
    job_.reset();
    joinFinishedWorkers();
    enamel_ = std::move(enamel), dentine_ = std::move(dentine), material_ = material, requested_ = true;
    walked_for_request_ = false;
    if (wait) {
        walked_for_request_ = true;
        walkTooth(*surfaces, material, nullptr, [this](std::shared_ptr<const Walk> walk) { walked_ = std::move(walk); });
        return;
    }
    // A walk again after an edit waits for the edits to pause: a brush stroke asks for one
    // every dab, and each would take the cores from the frames.
    const bool after_an_edit = walked_ != nullptr;
    job_ = std::make_shared<Job>();
    std::thread worker([job = job_, surfaces = std::move(surfaces), material, after_an_edit] {
        if (after_an_edit)
            for (int i = 0; i < 6 && !job->cancel; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
        if (!job->cancel)
            walkTooth(*surfaces, material, &job->cancel, [&job](std::shared_ptr<const Walk> walk) {
                std::lock_guard lock(job->guard);
                job->newest = std::move(walk);
                job->fresh = true;
            });
        job->done.store(true, std::memory_order_release);
    });
    workers_.push_back({job_, std::move(worker)});
}

bool ToothTransport::collect() {
    if (!job_) return false;
    const bool done = job_->done.load(std::memory_order_acquire);
    bool taken = false;
    {
        std::lock_guard lock(job_->guard);
        if (job_->fresh) {
            walked_ = job_->newest;
            walked_for_request_ = true;
            job_->fresh = false;
            taken = true;
        }
    }
    if (done) job_.reset();
    joinFinishedWorkers();
    return taken;
}

std::vector<glm::vec4> ToothTransport::vertexLight(const std::array<glm::dvec3, optics::kHarmonics>& environment) const {
    std::vector<glm::vec4> out;
    if (!walked_) return out;
    const Walk& walk = *walked_;
    const std::size_t vertices = walk.samples.nearest.size(), samples = walk.samples.vertices.size();
    out.resize(kVertexLight * vertices);
    std::vector<optics::PointFrame> frames(samples);
    for (std::size_t s = 0; s < samples; ++s)
        frames[s] = optics::pointFrame(glm::length(walk.normals[s]) > 0.f ? glm::normalize(glm::dvec3(walk.normals[s])) : glm::dvec3(0.0, 0.0, 1.0));
    // G's moments summed over the parts and channels, the first in the scene's frame: both
    // interpolate linearly, their ratio does not. One slope for the whole light: each part's
    // own is the noise of the paths that reached it (several times the slope, where few did),
    // and it would mottle the tooth in the parts' colours.
    std::vector<glm::vec3> across(samples, glm::vec3(0.f));
    std::vector<float> mean(samples, 0.f);
    auto sum = [](const glm::vec3& c) { return double(c.r) + double(c.g) + double(c.b); };
    for (int part = 0; part < optics::kSurfaceTransportParts; ++part) {
        std::vector<glm::vec3> light(samples);
        for (std::size_t s = 0; s < samples; ++s) {
            light[s] = walk.transport.light(s, optics::SurfaceTransportPart(part), environment);
            const std::array<glm::vec3, 3> m = walk.transport.exitMoments(s, optics::SurfaceTransportPart(part), environment);
            mean[s] += float(sum(m[0]));
            across[s] += glm::vec3(sum(m[1]) * frames[s].tangent + sum(m[2]) * frames[s].bitangent);
        }
        // The walked light, w = 1: a vertex walked.
        const std::vector<glm::vec3> light_at = layers::interpolateSamples(walk.samples, light);
        for (std::size_t v = 0; v < vertices; ++v) out[kVertexLight * v + std::size_t(part)] = glm::vec4(light_at[v], 1.f);
    }
    // s = 4 E[G (x, y)] / E[G], taken in full from a full walk's paths on. Its noise falls as one
    // over the root of the paths, so a slope weighted by paths / full never carries more noise
    // than a full walk's: a draft (16 paths) or a first pass is all but flat, rather than turned
    // this way and that by a noise larger than the slope itself.
    const float weight = std::min(1.f, float(walk.paths) / float(kFullSlopePaths));
    const std::vector<glm::vec3> across_at = layers::interpolateSamples(walk.samples, across);
    const std::vector<float> mean_at = layers::interpolateSamples(walk.samples, mean);
    for (std::size_t v = 0; v < vertices; ++v)
        out[kVertexLight * v + 3] = glm::vec4(mean_at[v] > 1e-6f ? weight * 4.f * across_at[v] / mean_at[v] : glm::vec3(0.f), 0.f);
    std::vector<glm::vec4> sky(samples);
    for (std::size_t s = 0; s < samples; ++s) sky[s] = walk.sky[s].packed();
    const std::vector<glm::vec4> sky_at_vertices = layers::interpolateSamples(walk.samples, sky);
    for (std::size_t v = 0; v < vertices; ++v) out[kVertexLight * v + 4] = sky_at_vertices[v];
    return out;
}

}  // namespace opal
